add_subdirectory(report)
add_subdirectory(cli)
add_subdirectory(viewport)
add_subdirectory(gui)
