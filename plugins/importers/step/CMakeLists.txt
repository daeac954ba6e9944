# The STEP/IGES importer: the only target that links OpenCASCADE. find_package(OpenCASCADE) is
# called here, not higher up, because its config adds compile definitions to the calling
# directory (docs/build-notes.md).
find_package(OpenCASCADE REQUIRED)

geocover_add_plugin(geocover_importer_step
    ID step
    KIND importer
    CLASS_NAME StepImporterPlugin
    SOURCES
        cad_reader.cpp
        cad_reader.h
        occt_progress.cpp
        occt_progress.h
        shape_tessellator.cpp
        shape_tessellator.h
        step_plugin.cpp
        step_plugin.h
    LIBRARIES
        TKSTEP TKIGES TKXSBase TKMesh TKBRep TKTopAlgo TKG3d TKG2d TKGeomBase TKMath TKernel
)
# SYSTEM: OCCT's headers are not warning-clean at our level.
target_include_directories(geocover_importer_step SYSTEM PRIVATE "${OpenCASCADE_INCLUDE_DIR}")
