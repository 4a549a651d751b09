# The core in four layers: common (errors, names, limits), opt (the problem and solver protocol),
# kinematics (the model, the sweep, the channels; no file formats) and io (files, CSV, YAML, plots,
# child processes). opt and kinematics know nothing of each other; io builds on kinematics.
# Ceres' Jet, header-only, is the forward-mode number of kinematics (channel.h) and opt
# (autodiff_problem.h): its headers, without its library.
add_library(suspopt_ceres_headers INTERFACE)
add_library(suspopt::ceres_headers ALIAS suspopt_ceres_headers)
set_target_properties(suspopt_ceres_headers PROPERTIES EXPORT_NAME ceres_headers)
target_include_directories(suspopt_ceres_headers SYSTEM INTERFACE
                           $<TARGET_PROPERTY:Ceres::ceres,INTERFACE_INCLUDE_DIRECTORIES>)

add_subdirectory(common)
add_subdirectory(opt)
add_subdirectory(kinematics)
add_subdirectory(io)

# All four, for programs that use the whole core.
add_library(suspopt_core INTERFACE)
add_library(suspopt::core ALIAS suspopt_core)
set_target_properties(suspopt_core PROPERTIES EXPORT_NAME core)
target_link_libraries(suspopt_core INTERFACE suspopt_common suspopt_opt suspopt_kinematics
                                             suspopt_io)
