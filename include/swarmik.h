/*
 * swarmik.h - inverse kinematics of redundant arms with swarm heuristics.
 *
 * A C99 library with no heap, no stdio and no exit: every state is a
 * caller-owned struct of fixed size.  Include this one header.
 */
#ifndef SWARMIK_H
#define SWARMIK_H

#include "swarmik/config.h"
#include "swarmik/robot.h"
#include "swarmik/kinematics.h"
#include "swarmik/rng.h"
#include "swarmik/problem.h"
#include "swarmik/result.h"
#include "swarmik/abc.h"
#include "swarmik/pso.h"
#include "swarmik/hybrid.h"
#include "swarmik/solver.h"
#include "swarmik/ik.h"
#include "swarmik/refine.h"
#include "swarmik/nullspace.h"
#include "swarmik/lookahead.h"
#include "swarmik/session.h"
#include "swarmik/collision.h"
#include "swarmik/keepout.h"
#include "swarmik/selfmotion.h"
#include "swarmik/solutions.h"
#include "swarmik/testfn.h"
#include "swarmik/orient.h"

#endif /* SWARMIK_H */
