# Motions (motion-and-planning.md §2–3): the motion bound and the certified motion test.
cdecom_add_test(test_motion SOURCES test_motion.cpp LIBS cdecom::core)
