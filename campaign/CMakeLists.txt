# The campaign runner: a library (grid, job ids, results store, executors, report) and the
# `campaign` program. It runs the solver as `sph` child processes and links the solver
# library only to read and validate scenes.
file(GLOB ISPH_CAMPAIGN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER ISPH_CAMPAIGN_SOURCES EXCLUDE REGEX ".*/main\\.cpp$")

add_library(isph_campaign STATIC ${ISPH_CAMPAIGN_SOURCES})
target_include_directories(isph_campaign PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(isph_campaign PUBLIC isph_solver)
target_compile_definitions(isph_campaign PRIVATE ISPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

add_executable(campaign ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)
target_link_libraries(campaign PRIVATE isph_campaign CLI11::CLI11)
add_dependencies(campaign sph)
