agm_add_test(test_core SOURCES
  test_log_odds.cpp test_cell_code.cpp test_adaptive_grid.cpp test_uniform_grid.cpp
  test_grid_properties.cpp test_map_agreement.cpp test_grid_config.cpp test_lookup_table.cpp test_finest_block.cpp
  LIBS agm_core LABELS core)
