# One folder per plugin kind, one folder per plugin (see docs/plugins.md).
add_subdirectory(importers)
add_subdirectory(criteria)
add_subdirectory(travel)
add_subdirectory(post)
add_subdirectory(kinematics)
add_subdirectory(coverage)
