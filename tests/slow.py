"""Which tests are ``slow``: left out of the fast subset ``python -m pytest -m "not slow"``.

CI runs everything (``python -m pytest``, the README's command); the fast subset is for the
edit-test loop: about 1 800 of the 3 800 tests, about two minutes of CPU in all, a little
over a minute on 2 cores (2026-12-25: 1795 of 3822 collected, 70 s). A test is slow when
its calls, or fixtures of its own, take about 0.6 s or more in all (1 s with the machine
loaded, measured once from the whole suite's ``--durations``; for a parametrised test the
sum over its cases). Whole
modules are slow where every test starts a browser, a notebook kernel, an example script or
a live server, or needs the whole robot corpus. ``tests/conftest.py`` marks them at
collection; ``tests/test_slow_list.py`` checks that every name here is a test that exists,
so the list cannot silently go stale.
"""

from __future__ import annotations

__all__ = ["SLOW_MODULES", "SLOW_TESTS", "is_slow"]

#: Modules all of whose tests are slow: headless Chromium, notebook kernels, example scripts,
#: the explorer's live server, MuJoCo simulations of exported models, Talos, Panda and
#: Cassie loaded for checks of their own; and the whole robot corpus (a module fixture
#: loading two dozen robots, seconds per worker) behind nearly every test.
SLOW_MODULES = frozenset(
    {
        "test_browser.py",
        "test_continuation_origins.py",
        "test_convert_toddlerbot.py",
        "test_examples.py",
        "test_explorer.py",
        "test_inverse_dynamics.py",
        "test_ik_limits.py",
        "test_ik_refusal_cause.py",
        "test_mjcf_any.py",
        "test_mujoco.py",
        "test_notebooks.py",
        "test_pinocchio_dynamics.py",
        "test_torques_conditioning.py",
        "test_types.py",
    }
)

#: Module -> its slow test functions (sweeps, subprocesses of the installed ``rsrkit``, kill
#: and crash tests, servers, the documentation build, MuJoCo simulations).
SLOW_TESTS: dict[str, tuple[str, ...]] = {
    "test_architecture.py": ("test_the_documentation_site_builds_strictly",),
    "test_atomic_temporaries.py": (
        "test_kill_9_in_the_middle_of_a_write_then_a_new_run_leaves_only_the_file",
    ),
    "test_broken_corpus.py": ("test_broken_folder_gives_its_error_and_changes_nothing",),
    "test_calibration_core.py": (
        "test_the_identification_jacobian_is_the_derivative_of_re_solved_forward_kinematics",
    ),
    "test_calibration_corpus.py": (
        "test_calibration_recovers_a_perturbed_corpus_robot",
        "test_fixed_joint_origins_are_recovered",
    ),
    "test_calibration_mjcf.py": (
        "test_an_mjcf_robot_calibrated_is_written_as_a_folder_that_reproduces_the_measurements",
    ),
    "test_engine_refusals.py": ("test_engine_refusals_are_the_python_ones",),
    "test_example_options.py": ("test_cassie_keeps_its_needs_unless_asked",),
    "test_canonical_json.py": (
        "test_numpys_simd_paths_off_print_the_same_bytes",
        "test_the_text_reads_back_within_5e_12_of_the_value",
    ),
    "test_canonical_numbers.py": (
        "test_canonical_text_reads_back_within_half_a_grid_step",
        "test_generate_with_numpys_simd_paths_off_writes_the_committed_bytes",
        "test_one_ulp_on_every_computed_value_leaves_the_bytes",
    ),
    "test_cli.py": (
        "test_bad_dimension_is_one_line_on_stderr",
        "test_bad_kinematics_input_is_one_line",
        "test_demo_reports_the_three_models",
        "test_fk_json_schema",
        "test_fk_uncoupled_needs_beta2_and_beta2_needs_uncoupled",
        "test_ik_json_round_trips_through_fk",
    ),
    "test_calibration_rsr.py": (
        "test_design_deviations_are_identified_to_the_noise",
        "test_per_leg_deviations_are_identified_to_the_noise",
        "test_poses_over_the_full_motor_range_calibrate_in_few_iterations",
    ),
    "test_cli_dof.py": ("test_error_from_the_installed_entry_point_has_no_traceback",),
    "test_cli_fuzz.py": ("test_hostile_value",),
    "test_cli_hostile.py": (
        "test_a_closed_pipe_is_no_traceback",
        "test_bad_values_give_one_line_and_exit_2",
        "test_plot_and_export_take_a_model",
        "test_plot_writes_the_format_its_extension_names",
        "test_workspace_model_json_and_plot",
    ),
    "test_cli_motion.py": (
        "test_errors_are_one_line",
        "test_trajectory_writes_the_plot_and_the_animation",
        "test_workspace_plot",
    ),
    "test_cli_torques.py": (
        "test_bad_arguments_give_one_line",
        "test_bad_pose_files_give_one_line",
    ),
    "test_cli_torques_advice.py": (  # Cassie loaded, its refusal solved
        "test_the_command_line_message_is_the_api_s_said_by_advice",
    ),
    "test_corpus_mjcf.py": ("test_mjcf_robot",),
    "test_corpus_rsrkit.py": ("test_new_corpus_robot_loads_right_or_refuses_in_one_line",),
    "test_corpus_reference.py": ("test_corpus_robot",),
    "test_convert_progress.py": ("test_the_command_shows_its_stages_on_a_terminal_only",),
    "test_design.py": (
        "test_a_failing_worker_task_is_one_rsrkit_error",  # a local Dask cluster
        "test_no_feasible_baseline_beats_the_front",
        "test_same_seed_same_front_serially_and_on_a_local_cluster",
        "test_the_search_completes_when_a_worker_is_killed_mid_run",
    ),
    "test_documented_lines.py": (
        "test_a_documented_command_runs",
        "test_a_documented_python_block_runs",
    ),
    "test_dof_axes.py": ("test_export_html_draws_the_analysis",),
    "test_example_robots.py": (
        "test_load_reads_an_sdf_file_and_the_example_name",
        "test_mobility_matches_the_hand_count",
        "test_the_viewer_page_of_cassie_carries_its_meshes",
    ),
    "test_explorer_cassie_home.py": (  # Cassie loaded, its explorer session built
        "test_the_knee_spring_loop_is_near_singular_in_any_units",
        "test_the_session_flags_it_at_home_in_the_page_s_words",
    ),
    "test_finite_screws.py": ("test_triangle_product_is_se3_composition_s1_first",),
    "test_fk_vs_closed_form.py": (
        "test_numerical_fk_equals_the_closed_form",
        "test_numerical_ik_equals_the_closed_form_ik",
    ),
    "test_generate_atomic.py": (
        "test_a_kill_at_any_step_leaves_the_old_set_or_the_new_one",
        "test_two_runs_at_once_do_not_interleave",
    ),
    "test_hostile_models.py": (  # one subprocess fixture feeding both parser bombs
        "test_a_5000_link_chain_is_refused_before_pinocchio_overflows",
        "test_an_element_with_200000_attributes_is_refused",
    ),
    "test_html_export.py": (
        "test_animated_page_is_self_contained",
        "test_pages_carry_a_legend_of_their_colours",
    ),
    "test_fk_scaling.py": (
        "test_a_block_that_is_not_square_is_decomposed_piece_by_piece",
        "test_the_band_engine_refuses_where_the_dense_one_does",
        "test_the_sparse_engines_return_the_dense_answers_and_refusals",
    ),
    "test_ik_reachable.py": (
        "test_frame_ik_meets_regular_targets_of_random_inputs",
        "test_frame_ik_meets_regular_targets_on_a_robot_we_did_not_write",
    ),
    "test_mjcf.py": ("test_cli_writes_the_same_file_as_the_api",),
    "test_mjcf_collision_geometry.py": (
        "test_collision_geoms_are_the_urdfs_collision_objects_one_to_one",
        "test_write_mjcf_of_panda_simulates_with_contacts_enabled",
    ),
    "test_mjcf_convert.py": ("test_the_writer_is_generic_a_urdf_folder_round_trips",),
    "test_mjcf_export_checked.py": (
        "test_a_massless_coupler_and_a_point_mass_crank_load_with_mujocos_bounds",
        "test_a_loop_mujoco_cannot_hold_is_refused_in_one_line_and_nothing_written",
        "test_corpus_robots_we_did_not_write_load_step_and_hold_their_loops",
        "test_every_corpus_robot_passes_the_check_and_needs_no_bounds",
    ),
    "test_mjcf_export_pair.py": (
        "test_a_kill_between_the_two_writes_leaves_a_consistent_pair_the_next_export_cleans",
    ),
    "test_mobility.py": ("test_dof_as_a_function_of_the_number_of_layers",),
    "test_mobility_tolerance.py": ("test_toddlerbot_dof_json_carries_the_tolerance",),
    "test_native.py": (
        "test_the_engine_returns_the_python_answer_on_seeded_sweeps",
        "test_without_the_engine_rsrkit_says_so_once_and_solves_in_python",
    ),
    "test_outputs_atomic.py": ("test_a_full_disk_keeps_the_previous_figure",),
    "test_plots.py": (
        "test_error_plot_draws_the_absolute_difference",
        "test_plot_command_writes_a_png_of_the_requested_size",
    ),
    "test_properties.py": (
        "test_inverse_of_forward_is_identity",
        "test_mobility_away_from_singularities",
    ),
    "test_refusals.py": (
        "test_a_warm_start_whose_paths_fail_falls_back_on_the_cold_prediction",
        "test_every_refusal_of_a_seeded_sweep_states_a_cause_that_holds",
        "test_the_reported_line_with_rsrkit_native_0_gives_a_named_error",
    ),
    "test_reliability.py": (
        "test_corpus_fk_near_home_has_no_wrong_answer",
        "test_corpus_ik_round_trips_on_an_end_effector",
        "test_corpus_models_that_cannot_load_say_why",
        "test_fk_sweep_has_no_wrong_answer",
        "test_ik_sweep_has_no_wrong_answer",
    ),
    "test_sdf_written.py": (
        "test_convert_with_numpys_simd_paths_off_writes_the_same_bytes",
        "test_written_loops_close_after_rsrkits_solve_at_home",
    ),
    "test_servers_hostile.py": ("test_ctrl_c_stops_the_explorer_promptly_after_hostile_messages",),
    "test_simulation_native.py": (
        "test_the_compiled_loop_runs_other_robots_as_python_does",
        "test_the_compiled_loop_runs_the_python_loop_s_trajectory",
    ),
    "test_simulation_projection.py": (
        "test_a_motor_path_into_a_singularity_is_refused_as_a_singularity",
    ),
    "test_trajectory_csv.py": ("test_a_motor_csv_is_simulated_and_tracked",),
    "test_view_cli.py": (
        "test_server_dies_with_its_parent",
        "test_view_answers_on_its_url_and_stops_without_leaving_a_server",
        "test_view_rejects_bad_inputs_in_one_line",
    ),
}


def is_slow(module: str, function: str) -> bool:
    """Whether the test ``function`` of the test file named ``module`` is slow."""
    return module in SLOW_MODULES or function in SLOW_TESTS.get(module, ())
