#pragma once
// Preconditioning and the nearby-LU solver now live in the one SystemSolver
// (solvers/system_solver.h); this header is kept so that includes of it still compile.
#include "solvers/system_solver.h"
