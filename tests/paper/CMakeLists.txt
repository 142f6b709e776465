# tests of the paper's algorithm as published (core/…/paper)
cdecom_add_test(test_paper_algorithm SOURCES test_paper_algorithm.cpp LIBS cdecom::core)
