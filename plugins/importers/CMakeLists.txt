# Importer plugins: one folder each (see docs/plugins.md).
add_subdirectory(step)
