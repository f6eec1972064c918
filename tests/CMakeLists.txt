find_package(GTest REQUIRED)
include(GoogleTest)

# ggtwin_add_test_suite(NAME DIR LIBRARIES ...): one GoogleTest executable from DIR/*_test.cc.
function(ggtwin_add_test_suite name dir)
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*_test.cc")
  if(NOT sources)
    return()
  endif()
  add_executable(${name} ${sources})
  target_link_libraries(${name} PRIVATE GTest::gtest_main ${ARGN})
  target_compile_definitions(${name} PRIVATE
    GGTWIN_TEST_BINARY_DIR="${CMAKE_BINARY_DIR}"
    GGTWIN_TEST_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  ggtwin_target_warnings(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "GGTWIN_PLUGIN_PATH=;OMP_NUM_THREADS=2")
endfunction()

ggtwin_add_test_suite(ggtwin_core_tests core ggtwin::core)
if(TARGET ggcnn_net)
  ggtwin_add_test_suite(ggcnn_tests ggcnn ggcnn_net)
endif()
