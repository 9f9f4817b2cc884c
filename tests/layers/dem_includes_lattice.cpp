// Compiled as the grains' module is: the fluid is not one of the modules it uses, so this must not compile
// (tests/CMakeLists.txt, "the layer rule").
#include "solver/dem/system.hpp"
#include "solver/lbm/lattice.hpp"
