find_package(GTest REQUIRED)
include(GoogleTest)

# The independent reference: ray integration with exact per-ray roots, sharing no code with the engine.
add_library(metavol_oracle STATIC ${CMAKE_CURRENT_SOURCE_DIR}/oracle/ray_volume.cpp ${CMAKE_CURRENT_SOURCE_DIR}/oracle/scene_oracle.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/oracle/reference_cache.cpp)
target_include_directories(metavol_oracle PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_oracle PUBLIC metavol_core TBB::tbb PRIVATE metavol_warnings)
target_compile_definitions(metavol_oracle PRIVATE METAVOL_ORACLE_REFERENCES="${CMAKE_CURRENT_SOURCE_DIR}/oracle/references.txt")
add_executable(metavol_oracle_tool ${CMAKE_CURRENT_SOURCE_DIR}/oracle/oracle_main.cpp)
set_target_properties(metavol_oracle_tool PROPERTIES OUTPUT_NAME metavol_oracle)
target_link_libraries(metavol_oracle_tool PRIVATE metavol_oracle)

# Baselines the benchmarks compare the subdivision against; not part of the product.
add_library(metavol_baselines STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench/baselines/uniform_sampling.cpp)
target_include_directories(metavol_baselines PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_baselines PUBLIC metavol_core TBB::tbb PRIVATE metavol_warnings)

# Scenes shared by tests and benchmarks: the oracle family and the moving copies of bundled scenes.
add_library(metavol_test_fixtures STATIC ${CMAKE_CURRENT_SOURCE_DIR}/fixtures/scene_family.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/test_support.cpp)
target_include_directories(metavol_test_fixtures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_test_fixtures PUBLIC metavol_core PRIVATE metavol_warnings)
target_compile_definitions(metavol_test_fixtures PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Core tests: they mirror core/ and name the paper's section or figure each one checks.
file(GLOB METAVOL_CORE_TESTS CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/scene/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/field/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/volume/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/graph/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/preserve/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/oracle/*_test.cpp)
add_executable(metavol_core_tests ${METAVOL_CORE_TESTS})
target_include_directories(metavol_core_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_core_tests PRIVATE metavol_test_fixtures metavol_core metavol_baselines metavol_oracle GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(metavol_core_tests PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
gtest_discover_tests(metavol_core_tests PROPERTIES LABELS core DISCOVERY_TIMEOUT 60)

# The command line against its contract (exit codes, JSON keys, messages).
file(GLOB METAVOL_CLI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cpp)
if(METAVOL_CLI_TESTS)
  add_executable(metavol_cli_tests ${METAVOL_CLI_TESTS})
  target_include_directories(metavol_cli_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_cli_tests PRIVATE metavol_test_fixtures metavol_core GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(metavol_cli_tests PRIVATE
    METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data" METAVOL_EXE="$<TARGET_FILE:metavol>")
  add_dependencies(metavol_cli_tests metavol)
  gtest_discover_tests(metavol_cli_tests PROPERTIES LABELS cli DISCOVERY_TIMEOUT 60)
endif()

# Not run by ctest: how honest --rel-error's estimate is, against runs refined to 1e-9.
add_executable(metavol_error_estimate_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/error_estimate_bench.cpp)
target_include_directories(metavol_error_estimate_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_error_estimate_bench PRIVATE metavol_test_fixtures metavol_core metavol_oracle)
target_compile_definitions(metavol_error_estimate_bench PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Not run by ctest: the mu solver's benchmark table (per-frame time, volume evaluations; bisection vs Illinois).
add_executable(metavol_preserve_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/preserve_bench.cpp)
target_include_directories(metavol_preserve_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(metavol_preserve_bench PRIVATE metavol_test_fixtures metavol_core metavol_oracle)
target_compile_definitions(metavol_preserve_bench PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Every seed and every crash the fuzzer ever found (tests/fuzz/corpus) replays through the fuzz target.
add_executable(metavol_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/scene_fuzzer.cpp ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/replay_main.cpp)
target_link_libraries(metavol_fuzz_replay PRIVATE metavol_core)
add_test(NAME fuzz_corpus_replay COMMAND metavol_fuzz_replay ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
set_tests_properties(fuzz_corpus_replay PROPERTIES LABELS core TIMEOUT 60)

# The Blender round trip (scripts/blender) with Debian's blender, run headless. scripts/setup.sh installs it;
# a configuration without it says so and leaves the test out.
find_program(METAVOL_BLENDER blender)
if(METAVOL_BLENDER AND TARGET metavol)
  add_test(NAME blender_round_trip
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/round_trip.sh $<TARGET_FILE:metavol> ${METAVOL_BLENDER}
            $<$<TARGET_EXISTS:metavol_python>:$<TARGET_FILE_DIR:metavol_python>>)
  set_tests_properties(blender_round_trip PROPERTIES LABELS blender TIMEOUT 600)
  # Every element type, negative elements, a turning element and a family against Blender's own surfaces and
  # field; and their round trip.
  add_test(NAME blender_field_identity
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/field_identity.sh $<TARGET_FILE:metavol> ${METAVOL_BLENDER})
  set_tests_properties(blender_field_identity PROPERTIES LABELS blender TIMEOUT 300)
  add_test(NAME blender_round_trip_v3
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/round_trip_v3.sh $<TARGET_FILE:metavol> ${METAVOL_BLENDER}
            $<$<TARGET_EXISTS:metavol_python>:$<TARGET_FILE_DIR:metavol_python>>)
  set_tests_properties(blender_round_trip_v3 PROPERTIES LABELS blender TIMEOUT 600)
  # Mantaflow's FLIP liquid, baked headless, kept by the Python module inside Blender (about 35 s).
  if(TARGET metavol_python)
    add_test(NAME blender_liquid
      COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/blender/liquid.sh $<TARGET_FILE:metavol> $<TARGET_FILE_DIR:metavol_python>
              ${METAVOL_BLENDER})
    set_tests_properties(blender_liquid PROPERTIES LABELS "blender;python" TIMEOUT 300)
  endif()
else()
  message(STATUS "blender not found: the Blender round trip test is left out (apt install blender)")
endif()

# Not run by ctest: drops-38 for 10,000 frames, resident memory and volume drift (tests/soak/soak.cpp).
add_executable(metavol_soak ${CMAKE_CURRENT_SOURCE_DIR}/soak/soak.cpp)
target_link_libraries(metavol_soak PRIVATE metavol_core)
target_compile_definitions(metavol_soak PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")

# Mesh tests (VTK extraction, the CGAL cross-check, the writers) and the mesh benchmark: only with the mesh module.
if(TARGET metavol_mesh)
  find_package(VTK REQUIRED COMPONENTS CommonCore CommonDataModel ImagingHybrid FiltersCore)
  add_library(metavol_vtk_baseline STATIC ${CMAKE_CURRENT_SOURCE_DIR}/bench/baselines/vtk_pipeline_volume.cpp)
  target_include_directories(metavol_vtk_baseline PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_vtk_baseline PUBLIC metavol_mesh PRIVATE ${VTK_LIBRARIES} metavol_warnings)
  vtk_module_autoinit(TARGETS metavol_vtk_baseline MODULES ${VTK_LIBRARIES})

  file(GLOB METAVOL_MESH_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/mesh/*.cpp)
  add_executable(metavol_mesh_tests ${METAVOL_MESH_TESTS})
  target_include_directories(metavol_mesh_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_mesh_tests PRIVATE metavol_test_fixtures metavol_mesh metavol_vtk_baseline GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(metavol_mesh_tests PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  gtest_discover_tests(metavol_mesh_tests PROPERTIES LABELS mesh DISCOVERY_TIMEOUT 60)

  # Not run by ctest: prints the extraction and cross-check times per frame.
  # The subdivision against uniform sampling and the VTK pipeline at equal error.
  add_executable(metavol_volume_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/volume_bench.cpp)
  target_include_directories(metavol_volume_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_volume_bench PRIVATE metavol_test_fixtures metavol_mesh metavol_vtk_baseline metavol_baselines metavol_oracle)
  target_compile_definitions(metavol_volume_bench PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data" METAVOL_WITH_MESH=1)
  add_executable(metavol_mesh_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/mesh_bench.cpp)
  target_include_directories(metavol_mesh_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_mesh_bench PRIVATE metavol_test_fixtures metavol_mesh)
  target_compile_definitions(metavol_mesh_bench PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
endif()

# The window: QtWidgets under Xvfb (scripts/test.sh runs ctest in xvfb-run) and render baselines.
if(TARGET metavol_ui)
  find_package(Qt5 REQUIRED COMPONENTS Widgets Test)
  find_package(VTK REQUIRED COMPONENTS GUISupportQt)
  file(GLOB METAVOL_UI_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/ui/*.cpp)
  add_executable(metavol_ui_tests ${METAVOL_UI_TESTS})
  target_include_directories(metavol_ui_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/ui)
  target_link_libraries(metavol_ui_tests PRIVATE metavol_ui metavol_oracle Qt5::Widgets Qt5::Test VTK::GUISupportQt
    GTest::gtest GTest::gtest_main)
  target_compile_definitions(metavol_ui_tests PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data"
    METAVOL_BASELINE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/ui/baselines")
  gtest_discover_tests(metavol_ui_tests PROPERTIES LABELS ui TIMEOUT 60 DISCOVERY_TIMEOUT 60)
  # Not run by ctest: the window's first picture, drag and playback rates on drops-38 and blob-1000.
  add_executable(metavol_window_bench ${CMAKE_CURRENT_SOURCE_DIR}/bench/window_bench.cpp ${CMAKE_CURRENT_SOURCE_DIR}/bench/drag_rate.cpp
   )
  target_include_directories(metavol_window_bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(metavol_window_bench PRIVATE metavol_test_fixtures metavol_ui Qt5::Widgets VTK::GUISupportQt)
  target_compile_definitions(metavol_window_bench PRIVATE METAVOL_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  # The window on a projector's and a large screen, decorated by a window manager (openbox).
  foreach(size 1280x720 1920x1080)
    add_test(NAME ui_on_screen_${size}
      COMMAND sh ${CMAKE_CURRENT_SOURCE_DIR}/ui/on_screen.sh ${size} $<TARGET_FILE:metavol_ui_tests>
              --gtest_filter=OnScreen.*:Timeline.IsPartOfTheWindowInEveryMode:BigScenes.*)
    set_tests_properties(ui_on_screen_${size} PROPERTIES LABELS ui TIMEOUT 120)
  endforeach()
endif()

# The Python module's tests (pytest), one ctest per file, with the built module first on the path and the built
# metavol to compare against; and the example notebook, run as a teacher would. Label python.
if(TARGET metavol_python)
  set(METAVOL_PYTHON_TEST_ENV "PYTHONPATH=${CMAKE_BINARY_DIR}/python" "METAVOL_EXE=$<TARGET_FILE:metavol>"
    "PYTHONDONTWRITEBYTECODE=1")
  file(GLOB METAVOL_PYTHON_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/python/test_*.py)
  foreach(test_file ${METAVOL_PYTHON_TESTS})
    get_filename_component(test_name ${test_file} NAME_WE)
    add_test(NAME python_${test_name}
      COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file}
      WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/python)
    set_tests_properties(python_${test_name} PROPERTIES LABELS python TIMEOUT 180
      ENVIRONMENT "${METAVOL_PYTHON_TEST_ENV}")
  endforeach()
  find_program(METAVOL_NBCONVERT jupyter-nbconvert)
  if(METAVOL_NBCONVERT)
    add_test(NAME python_notebook
      COMMAND ${METAVOL_NBCONVERT} --to notebook --execute --ExecutePreprocessor.timeout=120
              --output-dir ${CMAKE_CURRENT_BINARY_DIR}/notebook ${PROJECT_SOURCE_DIR}/docs/examples/notebook.ipynb
      WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}/docs/examples)
    set_tests_properties(python_notebook PROPERTIES LABELS python TIMEOUT 180 ENVIRONMENT "${METAVOL_PYTHON_TEST_ENV}")
  else()
    message(STATUS "jupyter-nbconvert not found: the example notebook's test is left out (apt install jupyter-nbconvert)")
  endif()
endif()
