lgt_test(core_test NO_CLI SOURCES run_files_test.cpp scene_test.cpp LIBS lgt::core)
