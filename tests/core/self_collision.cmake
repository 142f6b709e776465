# Self-collision between the arm's sections (motion-and-planning.md §4).
cdecom_add_test(test_self_collision SOURCES test_self_collision.cpp LIBS cdecom::core)
cdecom_add_test(test_motion_self SOURCES test_motion_self.cpp LIBS cdecom::core)
