ariadne_add_gtest(backends_test.cpp LIBS ariadne_sensor_backends LABELS unit)
