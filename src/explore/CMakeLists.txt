# agm::explore: the exploration loop, joining the simulator (agm::sim) and planning on the tree.
add_library(agm_explore STATIC explorer.cpp explore_loop.cpp)
add_library(agm::explore ALIAS agm_explore)
set_target_properties(agm_explore PROPERTIES EXPORT_NAME explore POSITION_INDEPENDENT_CODE ON)
target_link_libraries(agm_explore PUBLIC agm_sim agm_planning PRIVATE $<BUILD_INTERFACE:agm_warnings>)
