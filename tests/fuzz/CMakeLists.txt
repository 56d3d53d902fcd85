# The libFuzzer target (METAVOL_FUZZ=ON, clang). scripts/reliability.sh runs it for a bounded time over a copy of
# corpus/; the corpus itself replays in every test build as the fuzz_corpus_replay test (tests/CMakeLists.txt).
add_executable(metavol_scene_fuzzer scene_fuzzer.cpp)
target_link_libraries(metavol_scene_fuzzer PRIVATE metavol_core)
target_link_options(metavol_scene_fuzzer PRIVATE -fsanitize=fuzzer)
