# Tests for geocover::guiwidgets (offscreen Qt Widgets): the parameter form built from real
# plugin schemas, the viewpoint table and project tree over a real Document, the message log,
# preferences and the small dialogs. The widgets library exists once app/gui is in the build.
if(NOT TARGET geocover::guiwidgets)
    return()
endif()
find_package(Qt6 REQUIRED COMPONENTS Widgets)

geocover_add_test(test_widgets_parameter_form SOURCES test_parameter_form.cpp
                  LIBRARIES geocover::guiwidgets Qt6::Widgets LABELS gui widgets)
# The document views run real previews: the criteria come from the plugins through the same
# provider the programs use, the panel from the geometry test kit.
geocover_add_test(test_widgets_document_views SOURCES test_document_views.cpp
                  LIBRARIES geocover::guiwidgets geocover::host
                            geocover_geometry_testkit Qt6::Widgets
                  LABELS gui widgets TIMEOUT 120)
geocover_add_test(test_widgets_small SOURCES test_small_widgets.cpp
                  LIBRARIES geocover::guiwidgets Qt6::Widgets LABELS gui widgets)

# The plugins are loaded at run time, never linked: build them first.
foreach(plugin geocover_criterion_direct geocover_criterion_indirect)
    if(TARGET ${plugin})
        foreach(test test_widgets_parameter_form test_widgets_document_views test_widgets_small)
            add_dependencies(${test} ${plugin})
        endforeach()
    endif()
endforeach()
