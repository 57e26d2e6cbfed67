// VAMP's UR5, compiled for AVX2 (see vamp.hpp); its own translation unit keeps the compile of the
// generated code to one robot at a time.
#include "vamp_robot.hpp"

#include <vamp/robots/ur5.hh>

HP_VAMP_ROBOT(UR5, Ur5)
