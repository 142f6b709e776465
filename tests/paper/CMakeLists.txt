# tests of the paper's algorithm as published (core/…/paper)
