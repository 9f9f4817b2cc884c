// Compiled as the grains' module is: its own headers and the core's are in its include tree.
#include "solver/core/error.hpp"
#include "solver/dem/system.hpp"
