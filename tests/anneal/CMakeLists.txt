# nmanneal, the paper's simulated annealing as a TAO type (src/tao/anneal.c):
# accuracy against bnls on the Fig. 1d scene at n = 50, and seed reproducibility.
add_executable(test_anneal ${CMAKE_CURRENT_SOURCE_DIR}/../test_anneal.c)
target_include_directories(test_anneal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(test_anneal PRIVATE nemamorph)
add_test(NAME anneal COMMAND test_anneal)
set_tests_properties(anneal PROPERTIES LABELS "anneal" TIMEOUT 300)
nm_sanitize_tests()
