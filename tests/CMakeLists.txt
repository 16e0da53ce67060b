find_package(GTest REQUIRED)
include(GoogleTest)

# One test executable per area; each links the one library target.
function(quadsplit_test name)
  add_executable(${name} ${ARGN})
  target_link_libraries(${name} PRIVATE quadsplit quadsplit_warnings GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE QUADSPLIT_TEST_DATA="${CMAKE_CURRENT_SOURCE_DIR}/data")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()
quadsplit_test(test_quality test_quality.cpp)

quadsplit_test(test_check test_check.cpp)
add_executable(write_sample write_sample.cpp)
target_link_libraries(write_sample PRIVATE quadsplit quadsplit_warnings)
add_test(NAME readers COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/readers/check_readers.py $<TARGET_FILE:write_sample>)
quadsplit_test(test_writers test_writers.cpp)
quadsplit_test(test_poly_reader test_poly_reader.cpp)
