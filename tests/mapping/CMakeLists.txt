# agm::mapping: the pipeline (runs, the maps built in one pass, Table 1, the output folder).
agm_add_test(test_mapping SOURCES test_map_kind.cpp test_report.cpp test_build_maps.cpp test_mapping_folder.cpp
  LIBS agm_mapping LABELS mapping SHARDS 2 COST 30)
# (Two shards started first: as one process its whole runs took a minute under the
# sanitizers, the suite's longest test, and it was started fifth on a fresh build folder.)
