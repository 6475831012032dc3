# agm::mapping: the layer for a mapping run (so far the kinds of map it builds).
agm_add_test(test_mapping SOURCES test_map_kind.cpp LIBS agm_core LABELS mapping)
