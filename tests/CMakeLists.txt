add_executable(test_smoke c/test_smoke.c)
target_link_libraries(test_smoke PRIVATE cpg::cpg)
add_test(NAME smoke COMMAND test_smoke)
