# The bad-input corpus (tests/data/bad) against the readers, and the limits that protect the
# machine (tree extent, depth and node budget). Needs both agm::io and agm::sim.
if(TARGET agm_io AND TARGET agm_sim)
  agm_add_test(test_bad_inputs SOURCES test_bad_inputs.cpp LIBS agm_io agm_sim LABELS reliability)
endif()
