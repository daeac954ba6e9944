geocover_add_plugin(geocover_kinematics_opw
    ID opw KIND kinematics CLASS_NAME OpwKinematicsPlugin
    SOURCES opw_plugin.h opw_plugin.cpp
    LIBRARIES geocover::robot)
