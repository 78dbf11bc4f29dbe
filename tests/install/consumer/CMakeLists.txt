# A project outside the dsloc tree that uses the installed package (tests/install).
cmake_minimum_required(VERSION 3.25)
project(dsloc_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(dsloc 0.1 REQUIRED)
add_executable(consumer main.cc)
target_link_libraries(consumer PRIVATE dsloc::core dsloc::core_io)
# Every installed header compiles on its own include path (the test generates the file).
if(DSLOC_ALL_HEADERS_TU)
  add_library(all_headers OBJECT ${DSLOC_ALL_HEADERS_TU})
  target_link_libraries(all_headers PRIVATE dsloc::core dsloc::core_io)
endif()
