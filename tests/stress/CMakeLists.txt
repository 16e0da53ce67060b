# The stress campaign (make stress) and a quick sample of it in the suite.
add_executable(quadsplit_stress stress_campaign.cpp ../support/adversarial_domains.cpp ../support/domain_generator.cpp)
target_link_libraries(quadsplit_stress PRIVATE quadsplit quadsplit_warnings Threads::Threads)
target_include_directories(quadsplit_stress PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
# 2400 small domains (scale 0.3) of every kind on both cores; 600 under the
# sanitizers.
# Sanitizer builds run 3-6x slower, so their time bounds are scaled by 8.
if(QUADSPLIT_SANITIZE)
  set(stress_sample_count 600)
  set(stress_time_scale 8)
else()
  set(stress_sample_count 2400)
  set(stress_time_scale 1)
endif()
add_test(NAME stress_sample
         COMMAND quadsplit_stress --count ${stress_sample_count} --scale 0.3 --threads 2
                 --time-scale ${stress_time_scale}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/stress-failures)
set_tests_properties(stress_sample PROPERTIES PROCESSORS 2 TIMEOUT 300)
