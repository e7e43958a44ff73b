/*
 * sizes.c - one object of each swarmik state type, for `make size`.
 *
 * Never linked: `make size` compiles it for the target and reads each
 * symbol's size with nm -S, which is sizeof as the target's compiler lays
 * the struct out (alignment and padding included), without running anything.
 */
#include "swarmik.h"

swarmik_robot size_of_swarmik_robot;
swarmik_ik size_of_swarmik_ik;
swarmik_problem size_of_swarmik_problem;
swarmik_result size_of_swarmik_result;
swarmik_abc size_of_swarmik_abc;
swarmik_pso size_of_swarmik_pso;
swarmik_rng size_of_swarmik_rng;
swarmik_hybrid size_of_swarmik_hybrid;
swarmik_solver size_of_swarmik_solver;
