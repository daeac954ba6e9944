geocover_add_plugin(geocover_kinematics_kdl
    ID kdl KIND kinematics CLASS_NAME KdlKinematicsPlugin
    SOURCES kdl_plugin.h kdl_plugin.cpp
    LIBRARIES geocover::robot)
