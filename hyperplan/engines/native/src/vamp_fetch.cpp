// VAMP's Fetch, compiled for AVX2 (see vamp.hpp); its own translation unit keeps the compile of the
// generated code to one robot at a time.
#include "vamp_robot.hpp"

#include <vamp/robots/fetch.hh>

HP_VAMP_ROBOT(Fetch, Fetch)
