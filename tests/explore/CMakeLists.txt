agm_add_test(test_explore SOURCES test_explorer.cpp LIBS agm_explore LABELS "explore;slow")
