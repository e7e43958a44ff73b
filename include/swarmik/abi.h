/*
 * swarmik/abi.h - link names that carry the build's configuration.
 *
 * The size of every state struct depends on the precision and the limits
 * (config.h), so a program compiled against headers of one configuration
 * and linked with a library of another would corrupt memory, silently.
 * Instead, every function swarmik exports is renamed here to a name that
 * ends in the configuration, e.g. with REAL=double and the default limits
 *     swarmik_fk_position -> swarmik_fk_position__d_j16_d32_p320_i1
 * (d or f: double or float; j, d, p: SWARMIK_MAX_JOINTS, _DIM, _POP;
 * i: SWARMIK_ABC_INCREMENTAL), and such a mismatch fails to link, naming
 * the function.  Code keeps using the plain names.
 *
 * Adding a function to the library: add its line below (alphabetical).
 * `make test` (abi-test, tests/abi/nm.sh) fails on any exported swarmik_
 * symbol without the tag, and names the lines that are missing.
 */
#ifndef SWARMIK_ABI_H
#define SWARMIK_ABI_H

#ifdef SWARMIK_REAL_FLOAT
#define SWARMIK_ABI_PASTE(n, j, d, p, i) n##__f_j##j##_d##d##_p##p##_i##i
#else
#define SWARMIK_ABI_PASTE(n, j, d, p, i) n##__d_j##j##_d##d##_p##p##_i##i
#endif
/* One more level, so that the limits are expanded to their values first. */
#define SWARMIK_ABI_EXPAND(n, j, d, p, i) SWARMIK_ABI_PASTE(n, j, d, p, i)
#define SWARMIK_ABI(name) SWARMIK_ABI_EXPAND(name, SWARMIK_MAX_JOINTS, SWARMIK_MAX_DIM, \
                                             SWARMIK_MAX_POP, SWARMIK_ABC_INCREMENTAL)

/* The public functions (include/swarmik/). */
#define swarmik_collision_init SWARMIK_ABI(swarmik_collision_init)
#define swarmik_collision_add_sphere SWARMIK_ABI(swarmik_collision_add_sphere)
#define swarmik_obstacle_sphere SWARMIK_ABI(swarmik_obstacle_sphere)
#define swarmik_obstacle_capsule SWARMIK_ABI(swarmik_obstacle_capsule)
#define swarmik_obstacle_box SWARMIK_ABI(swarmik_obstacle_box)
#define swarmik_collision_add_obstacle SWARMIK_ABI(swarmik_collision_add_obstacle)
#define swarmik_collision_ignore SWARMIK_ABI(swarmik_collision_ignore)
#define swarmik_collision_check SWARMIK_ABI(swarmik_collision_check)
#define swarmik_obstacle_distance SWARMIK_ABI(swarmik_obstacle_distance)
#define swarmik_collision_clearance SWARMIK_ABI(swarmik_collision_clearance)
#define swarmik_collision_self_pair SWARMIK_ABI(swarmik_collision_self_pair)
#define swarmik_keepout_init SWARMIK_ABI(swarmik_keepout_init)
#define swarmik_keepout_penalty SWARMIK_ABI(swarmik_keepout_penalty)
#define swarmik_abc_config_check SWARMIK_ABI(swarmik_abc_config_check)
#define swarmik_abc_config_default SWARMIK_ABI(swarmik_abc_config_default)
#define swarmik_abc_init SWARMIK_ABI(swarmik_abc_init)
#define swarmik_abc_result SWARMIK_ABI(swarmik_abc_result)
#define swarmik_abc_run SWARMIK_ABI(swarmik_abc_run)
#define swarmik_abc_step SWARMIK_ABI(swarmik_abc_step)
#define swarmik_ackley SWARMIK_ABI(swarmik_ackley)
#define swarmik_axis_error SWARMIK_ABI(swarmik_axis_error)
#define swarmik_cos_sin SWARMIK_ABI(swarmik_cos_sin)
#define swarmik_deg2rad SWARMIK_ABI(swarmik_deg2rad)
#define swarmik_distance SWARMIK_ABI(swarmik_distance)
#define swarmik_fk_axes SWARMIK_ABI(swarmik_fk_axes)
#define swarmik_fk_axes_fast SWARMIK_ABI(swarmik_fk_axes_fast)
#define swarmik_fk_chain SWARMIK_ABI(swarmik_fk_chain)
#define swarmik_fk_frame_poses SWARMIK_ABI(swarmik_fk_frame_poses)
#define swarmik_fk_frames SWARMIK_ABI(swarmik_fk_frames)
#define swarmik_fk_pose SWARMIK_ABI(swarmik_fk_pose)
#define swarmik_fk_position SWARMIK_ABI(swarmik_fk_position)
#define swarmik_fk_position_fast SWARMIK_ABI(swarmik_fk_position_fast)
#define swarmik_fk_trig SWARMIK_ABI(swarmik_fk_trig)
#define swarmik_fk_trig_fast SWARMIK_ABI(swarmik_fk_trig_fast)
#define swarmik_ft_table SWARMIK_ABI(swarmik_ft_table)
#define swarmik_griewank SWARMIK_ABI(swarmik_griewank)
#define swarmik_hybrid_config_check SWARMIK_ABI(swarmik_hybrid_config_check)
#define swarmik_hybrid_config_default SWARMIK_ABI(swarmik_hybrid_config_default)
#define swarmik_hybrid_init SWARMIK_ABI(swarmik_hybrid_init)
#define swarmik_hybrid_result SWARMIK_ABI(swarmik_hybrid_result)
#define swarmik_hybrid_run SWARMIK_ABI(swarmik_hybrid_run)
#define swarmik_hybrid_step SWARMIK_ABI(swarmik_hybrid_step)
#define swarmik_hybrid_swarm_field SWARMIK_ABI(swarmik_hybrid_swarm_field)
#define swarmik_ik_assess SWARMIK_ABI(swarmik_ik_assess)
#define swarmik_ik_errors SWARMIK_ABI(swarmik_ik_errors)
#define swarmik_ik_init SWARMIK_ABI(swarmik_ik_init)
#define swarmik_ik_init_axis SWARMIK_ABI(swarmik_ik_init_axis)
#define swarmik_ik_init_pose SWARMIK_ABI(swarmik_ik_init_pose)
#define swarmik_ik_judge SWARMIK_ABI(swarmik_ik_judge)
#define swarmik_ik_objective SWARMIK_ABI(swarmik_ik_objective)
#define swarmik_ik_objective_fast SWARMIK_ABI(swarmik_ik_objective_fast)
#define swarmik_ik_objective_tol SWARMIK_ABI(swarmik_ik_objective_tol)
#define swarmik_ik_request_check SWARMIK_ABI(swarmik_ik_request_check)
#define swarmik_ik_request_default SWARMIK_ABI(swarmik_ik_request_default)
#define swarmik_ik_session_init SWARMIK_ABI(swarmik_ik_session_init)
#define swarmik_ik_session_result SWARMIK_ABI(swarmik_ik_session_result)
#define swarmik_ik_session_run SWARMIK_ABI(swarmik_ik_session_run)
#define swarmik_ik_session_step SWARMIK_ABI(swarmik_ik_session_step)
#define swarmik_ik_use_libm SWARMIK_ABI(swarmik_ik_use_libm)
#define swarmik_ik_verdict_name SWARMIK_ABI(swarmik_ik_verdict_name)
#define swarmik_max_change SWARMIK_ABI(swarmik_max_change)
#define swarmik_orientation SWARMIK_ABI(swarmik_orientation)
#define swarmik_paper_table SWARMIK_ABI(swarmik_paper_table)
#define swarmik_problem_check SWARMIK_ABI(swarmik_problem_check)
#define swarmik_problem_eval SWARMIK_ABI(swarmik_problem_eval)
#define swarmik_problem_init SWARMIK_ABI(swarmik_problem_init)
#define swarmik_problem_prefer SWARMIK_ABI(swarmik_problem_prefer)
#define swarmik_problem_within_bounds SWARMIK_ABI(swarmik_problem_within_bounds)
#define swarmik_pso_config_check SWARMIK_ABI(swarmik_pso_config_check)
#define swarmik_pso_config_default SWARMIK_ABI(swarmik_pso_config_default)
#define swarmik_pso_config_inertia SWARMIK_ABI(swarmik_pso_config_inertia)
#define swarmik_pso_init SWARMIK_ABI(swarmik_pso_init)
#define swarmik_pso_result SWARMIK_ABI(swarmik_pso_result)
#define swarmik_pso_run SWARMIK_ABI(swarmik_pso_run)
#define swarmik_pso_step SWARMIK_ABI(swarmik_pso_step)
#define swarmik_quat_rotation SWARMIK_ABI(swarmik_quat_rotation)
#define swarmik_rad2deg SWARMIK_ABI(swarmik_rad2deg)
#define swarmik_rastrigin SWARMIK_ABI(swarmik_rastrigin)
#define swarmik_refine SWARMIK_ABI(swarmik_refine)
#define swarmik_refine_config_check SWARMIK_ABI(swarmik_refine_config_check)
#define swarmik_refine_config_default SWARMIK_ABI(swarmik_refine_config_default)
#define swarmik_refine_pose SWARMIK_ABI(swarmik_refine_pose)
#define swarmik_refine_toward SWARMIK_ABI(swarmik_refine_toward)
#define swarmik_rng_below SWARMIK_ABI(swarmik_rng_below)
#define swarmik_rng_range SWARMIK_ABI(swarmik_rng_range)
#define swarmik_rng_seed SWARMIK_ABI(swarmik_rng_seed)
#define swarmik_rng_u32 SWARMIK_ABI(swarmik_rng_u32)
#define swarmik_rng_unit SWARMIK_ABI(swarmik_rng_unit)
#define swarmik_robot_beyond_reach SWARMIK_ABI(swarmik_robot_beyond_reach)
#define swarmik_robot_build SWARMIK_ABI(swarmik_robot_build)
#define swarmik_robot_init SWARMIK_ABI(swarmik_robot_init)
#define swarmik_robot_paper SWARMIK_ABI(swarmik_robot_paper)
#define swarmik_robot_reach SWARMIK_ABI(swarmik_robot_reach)
#define swarmik_robot_within_limits SWARMIK_ABI(swarmik_robot_within_limits)
#define swarmik_rosenbrock SWARMIK_ABI(swarmik_rosenbrock)
#define swarmik_rotation_error SWARMIK_ABI(swarmik_rotation_error)
#define swarmik_seed_derive SWARMIK_ABI(swarmik_seed_derive)
#define swarmik_solutions_config_check SWARMIK_ABI(swarmik_solutions_config_check)
#define swarmik_solutions_config_default SWARMIK_ABI(swarmik_solutions_config_default)
#define swarmik_solutions_count SWARMIK_ABI(swarmik_solutions_count)
#define swarmik_solutions_get SWARMIK_ABI(swarmik_solutions_get)
#define swarmik_solutions_init SWARMIK_ABI(swarmik_solutions_init)
#define swarmik_solutions_run SWARMIK_ABI(swarmik_solutions_run)
#define swarmik_solutions_step SWARMIK_ABI(swarmik_solutions_step)
#define swarmik_solver_after_init SWARMIK_ABI(swarmik_solver_after_init)
#define swarmik_solver_after_iteration SWARMIK_ABI(swarmik_solver_after_iteration)
#define swarmik_solver_begin SWARMIK_ABI(swarmik_solver_begin)
#define swarmik_solver_config_check SWARMIK_ABI(swarmik_solver_config_check)
#define swarmik_solver_config_default SWARMIK_ABI(swarmik_solver_config_default)
#define swarmik_solver_find SWARMIK_ABI(swarmik_solver_find)
#define swarmik_solver_init SWARMIK_ABI(swarmik_solver_init)
#define swarmik_solver_name SWARMIK_ABI(swarmik_solver_name)
#define swarmik_solver_offer SWARMIK_ABI(swarmik_solver_offer)
#define swarmik_solver_offer_strided SWARMIK_ABI(swarmik_solver_offer_strided)
#define swarmik_solver_result SWARMIK_ABI(swarmik_solver_result)
#define swarmik_solver_run SWARMIK_ABI(swarmik_solver_run)
#define swarmik_solver_step SWARMIK_ABI(swarmik_solver_step)
#define swarmik_solver_summary SWARMIK_ABI(swarmik_solver_summary)
#define swarmik_sphere SWARMIK_ABI(swarmik_sphere)
#define swarmik_sphere_direction SWARMIK_ABI(swarmik_sphere_direction)
#define swarmik_status_name SWARMIK_ABI(swarmik_status_name)
#define swarmik_testfn_bound SWARMIK_ABI(swarmik_testfn_bound)
#define swarmik_transform_mul SWARMIK_ABI(swarmik_transform_mul)
#define swarmik_transform_quat SWARMIK_ABI(swarmik_transform_quat)
#define swarmik_transform_rpy SWARMIK_ABI(swarmik_transform_rpy)

#endif /* SWARMIK_ABI_H */
