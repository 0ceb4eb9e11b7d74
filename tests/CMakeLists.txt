# Tests: one GoogleTest executable per folder, tests/NAME/*.cpp -> test_NAME, linked to the libraries
# given below. Every test gets a label and a timeout. Data paths are passed as absolute paths:
#   HELMWAVE_SOURCE_DIR, HELMWAVE_RESOURCE_DIR, HELMWAVE_SHARED_DIR, HELMWAVE_BINARY_DIR.
function(helmwave_test_folder name)
  cmake_parse_arguments(ARG "" "LABEL;TIMEOUT" "LIBRARIES" ${ARGN})
  file(GLOB folder_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT folder_sources)
    return()
  endif()
  foreach(library ${ARG_LIBRARIES})
    if(NOT TARGET ${library})
      message(STATUS "tests/${name} skipped: ${library} is not built")
      return()
    endif()
  endforeach()
  if(NOT ARG_TIMEOUT)
    set(ARG_TIMEOUT 300)
  endif()
  add_executable(test_${name} ${folder_sources})
  target_include_directories(test_${name} PRIVATE ${PROJECT_SOURCE_DIR})
  target_link_libraries(test_${name} PRIVATE ${ARG_LIBRARIES} GTest::gtest GTest::gtest_main helmwave_warnings)
  target_compile_definitions(test_${name} PRIVATE
    HELMWAVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}" HELMWAVE_RESOURCE_DIR="${HELMWAVE_RESOURCE_DIR}"
    HELMWAVE_SHARED_DIR="${HELMWAVE_SHARED_DIR}" HELMWAVE_BINARY_DIR="${PROJECT_BINARY_DIR}"
    HELMWAVE_CLI="$<TARGET_FILE_DIR:test_${name}>/helmwave-cli")
  gtest_discover_tests(test_${name} PROPERTIES LABELS ${ARG_LABEL} TIMEOUT ${ARG_TIMEOUT}
                       DISCOVERY_TIMEOUT 60)
endfunction()

helmwave_test_folder(common LABEL core LIBRARIES helmwave_common)
helmwave_test_folder(mesh LABEL core LIBRARIES helmwave_mesh)
helmwave_test_folder(hydrostatics LABEL core LIBRARIES helmwave_hydrostatics helmwave_mesh)
helmwave_test_folder(waves LABEL core LIBRARIES helmwave_waves)
helmwave_test_folder(bem LABEL core LIBRARIES helmwave_bem helmwave_mesh)
helmwave_test_folder(basic_flow LABEL core LIBRARIES helmwave_basic_flow helmwave_mesh)
helmwave_test_folder(maneuvering LABEL core LIBRARIES helmwave_maneuvering)
helmwave_test_folder(seakeeping LABEL core LIBRARIES helmwave_seakeeping helmwave_mesh)
helmwave_test_folder(drift LABEL core LIBRARIES helmwave_drift)
helmwave_test_folder(coupling LABEL core LIBRARIES helmwave_coupling helmwave_mesh)
helmwave_test_folder(scenario LABEL core LIBRARIES helmwave_scenario helmwave_mesh)
helmwave_test_folder(io LABEL io LIBRARIES helmwave_io helmwave_mesh helmwave_hydrostatics)
# Command-line tests run the real helmwave-cli binary (HELMWAVE_CLI) and check output, messages, exit codes.
helmwave_test_folder(cli LABEL cli LIBRARIES helmwave_common helmwave_io)  # io: WAMIT's reference tables
if(TARGET test_cli)
  add_dependencies(test_cli helmwave-cli)
endif()
helmwave_test_folder(render LABEL render LIBRARIES helmwave_render helmwave_headless)
# tests/ui: Qt Test (worker, main window) and Xvfb smoke tests of the real helmwave binary.
add_subdirectory(ui)
# libFuzzer targets for the mesh readers (clang, -DHELMWAVE_FUZZ=ON only).
add_subdirectory(fuzz)

# One .clang-format for the whole tree, checked with the rest of the suite.
add_test(NAME style.clang_format COMMAND ${PROJECT_SOURCE_DIR}/scripts/check-format)
set_tests_properties(style.clang_format PROPERTIES LABELS style TIMEOUT 120 SKIP_RETURN_CODE 77)
