# Pure computation: no I/O, no threads (ARCHITECTURE.md section 6). One library per folder.
add_subdirectory(mesh)
add_subdirectory(solve)
add_subdirectory(gel)
add_subdirectory(needle)
add_subdirectory(constraint)
add_subdirectory(sim)
add_subdirectory(inverse)
