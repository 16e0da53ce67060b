cmake_minimum_required(VERSION 3.25)
project(quadsplit VERSION 0.1.0 LANGUAGES CXX)

option(QUADSPLIT_WERROR "Treat compiler warnings as errors" ON)
option(QUADSPLIT_BUILD_TESTS "Build the test suite" ON)
option(QUADSPLIT_BUILD_BENCH "Build the benchmarks" ON)
option(QUADSPLIT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(Threads REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)

# Warning flags shared by every target of the project (not global flags).
add_library(quadsplit_warnings INTERFACE)
target_compile_options(quadsplit_warnings INTERFACE
  $<$<CXX_COMPILER_ID:GNU,Clang>:-Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion>
  $<$<AND:$<BOOL:${QUADSPLIT_WERROR}>,$<CXX_COMPILER_ID:GNU,Clang>>:-Werror>)
if(QUADSPLIT_SANITIZE)
  target_compile_options(quadsplit_warnings INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(quadsplit_warnings INTERFACE -fsanitize=address,undefined)
endif()

add_library(quadsplit)
target_compile_features(quadsplit PUBLIC cxx_std_20)
target_include_directories(quadsplit
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(quadsplit PRIVATE quadsplit_warnings nlohmann_json::nlohmann_json Threads::Threads)
add_subdirectory(src)

add_executable(quadsplit_cli app/main.cpp)
set_target_properties(quadsplit_cli PROPERTIES OUTPUT_NAME quadsplit)
target_link_libraries(quadsplit_cli PRIVATE quadsplit quadsplit_warnings CLI11::CLI11 nlohmann_json::nlohmann_json)
target_sources(quadsplit_cli PRIVATE app/check_command.cpp)
if(NOT QUADSPLIT_SANITIZE)
  target_sources(quadsplit_cli PRIVATE app/huge_page_new.cpp)  # the sanitizers bring their own operator new
endif()

if(QUADSPLIT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(QUADSPLIT_BUILD_BENCH)
  add_subdirectory(bench)
endif()
