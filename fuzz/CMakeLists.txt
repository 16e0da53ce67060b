# libFuzzer targets for quadsplit, a separate CMake project so the normal
# (gcc) build is unaffected. Needs clang with libFuzzer (Debian: clang-14,
# libclang-rt-14-dev; scripts/install-deps.sh fuzz). `make fuzz` / `make fuzz-ci`:
#   CXX=clang++-14 cmake -S fuzz -B build-fuzz -G Ninja && cmake --build build-fuzz
cmake_minimum_required(VERSION 3.25)
project(quadsplit_fuzz LANGUAGES CXX)

if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "the fuzz targets need clang with libFuzzer: configure with CXX=clang++-14")
endif()
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# The library itself, instrumented for coverage and checked by ASan + UBSan.
set(QUADSPLIT_BUILD_TESTS OFF CACHE BOOL "" FORCE)
set(QUADSPLIT_BUILD_BENCH OFF CACHE BOOL "" FORCE)
set(QUADSPLIT_WERROR OFF CACHE BOOL "" FORCE)
add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined
                    -fno-omit-frame-pointer)
add_link_options(-fsanitize=address,undefined)
add_subdirectory(.. quadsplit EXCLUDE_FROM_ALL)

function(quadsplit_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE quadsplit)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/../src)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()
quadsplit_fuzzer(fuzz_poly_reader)
quadsplit_fuzzer(fuzz_json_reader)
quadsplit_fuzzer(fuzz_mesh)
