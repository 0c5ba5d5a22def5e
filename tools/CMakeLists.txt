add_subdirectory(config)
add_subdirectory(output)
add_subdirectory(cli)
add_subdirectory(analysis)
