ariadne_add_gtest(pose_log_test.cpp LIBS ariadne_mapper_pose_log LABELS unit)
