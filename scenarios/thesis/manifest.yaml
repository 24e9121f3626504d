# Machine-readable index of the thesis chapter 4 reproduction (offline planning, sections 4.4-4.9
# and the IPOPT rows of Table 4.6; online planning, sections 4.10-4.11, flown with `iceplan mpc`).
# One entry per figure panel and per table row.
#
# Read by scripts/figures.py (renders every entry with `kinds` whose output directory exists) and
# by scripts/thesis_table.py (generates scenarios/thesis/README.md; that README is never edited
# by hand: change the text here and regenerate).
#
# Fields of an entry:
#   id                      figure panel or table row; the figure file is <id>.<format>
#                           (an entry with several kinds gets <id>_<kind>.<format>)
#   source                  where in the thesis
#   caption                 the thesis's caption (figures) or row description (tables)
#   scenario                the scenario file, relative to the repository root; its `output:`
#                           names the iceplan output directory the entry is drawn from
#   b_row                   docs/formulation.md reference row, or null (figure without a table row)
#   kinds                   plots: path | path_vs_sim | inputs | states | uncertainty | distance
#                           (output of `iceplan solve`), mpc_path | mpc_distance | mpc_solve |
#                           mpc_uncertainty (output of `iceplan mpc`: an entry whose scenario has
#                           an `mpc:` section is an online-planning entry, flown, not solved);
#                           [] for a table row whose run is already drawn by a figure entry
#   thesis_says             the thesis's own words about the result (quoted or closely
#                           paraphrased; [sic] spelling corrected)
#   thesis_iterations, thesis_cpu_s
#                           Ipopt iterations / CPU seconds the thesis reports for this run
#                           (docs/formulation.md's table, per B row), null where it reports none
#   thesis_solution         optimal | acceptable, where the thesis says
#   thesis_overflown        {target name: true|false}: whether the thesis's path passes directly
#                           above that target (true) or explicitly not (false); a target not
#                           listed is unknown. Only on figure entries (the thesis describes
#                           paths in its figures, not its tables).
#   thesis_overflown_count  how many targets the thesis's path passes above, where it says so but
#                           not which ones
#   thesis_rk4_deviation_m  the thesis's (approximate) largest planned-vs-RK4 position deviation
# Online-planning entries only (sections 4.10-4.11):
#   thesis_closest          {target name: {m, t_s, to}}: the flown path's closest approach the
#                           thesis reports, in metres at t_s seconds; to = reported (the target's
#                           last reported position, what the planner aimed at) or true (the
#                           drifting iceberg itself)
#   thesis_open_loop_end_offset_m
#                           how far the first plan's inputs flown open loop end from the plan's end
#   thesis_solve_s          the thesis's solve times of the first MPC steps, in order
#   thesis_crashed_after_steps
#                           the number of steps after which the thesis's controller crashed
# "Overflown" on iceplan's side: a planned node within overflight_radius_m of the target (offline);
# a sample of the flown path (every RK4 step, T/10) within it of the target's true position
# (online).

overflight_radius_m: 5.0
# An online entry's closest approach differs in kind from the thesis's when it is more than this
# far from the thesis's distance or happens more than this long before or after it (a different
# pass).
mpc_closest_tolerance_m: 5.0
mpc_closest_tolerance_s: 3.0

assumptions:
  - >-
    Fig. 4.4a-c (2 targets, distance minimizing) is not a docs/formulation.md row and the thesis
    gives neither horizon nor weights for it. Chosen: targets T2 ((100,100) and (100,150), as in
    section 4.9.2), 60 segments of 1.0 s (as the 4-target runs of the same section, Fig. 4.5 /
    Table 4.4, so the two figures differ only in the target set), and the "typical" weights of
    section 4.8.3: quadratic W_T = 10, W_a = 120, W_r = 5; norm W_T = 10, W_a = 100, W_r = 1;
    exponential W_T = 100, W_a = 1, W_r = 1 with k = 0.007 for both targets. The same weights
    as the 4-target files (B6, B7, B8).
  - >-
    Fig. 4.7 (uncertainty, 2 targets) is not a Table 4.5 row: section 4.9.2 says both uncertainty
    models have "the same parameters as in the previous example" (Fig. 4.6 / B9: k = 0.05,
    gamma = 100, b = 5, U(0) = 100, W_T = 100, W_a = 10, W_r = 1), so its own file uses k = 0.05;
    the horizon is not stated: 30 segments of 1.0 s, as in the previous example. The nearest
    table row, B10, has k = 0.03.
  - >-
    Fig. 4.8a (2x2 grid) is mapped to B14 (60 segments), not B13 (30 segments): the figure's S is
    not stated, but "all targets are closely flown by at least twice" and one "three times" does
    not fit in 30 s at these speeds. Fig. 4.8b (3x3 grid) is B15, the only 9-target row.
  - >-
    Fig. 4.1 and 4.2 are B2 (the thesis gives 0.733 CPU s for them, the T = 1.0 row of Table 4.2);
    Fig. 4.3a is B1 (T = 0.5) and Fig. 4.3b is B3 (T = 2.0).
  - >-
    Grid targets are named `t<i><j>`, i the north index and j the east index, in docs/formulation.md's
    north-major order: t00 (100,100), t01 (100,150), t10 (150,100), t11 (150,150) for the 2x2
    grid. The thesis plots east on x and north on y, so "lower left" is t00, "south-eastern" of
    the 2x2 grid is t01 (100,150), "lower right" of the 3x3 grid is t02 (100,200), "top right"
    t22 and "middle" t11.
  - >-
    Panels of Fig. 4.6 and 4.7: a = path, b = uncertainty (the thesis text calls both panels of
    Fig. 4.6 "4.6b"; its Fig. 4.7b is the uncertainties). Fig. 4.2a = inputs, 4.2b = speed and
    heading (their captions).
  - >-
    "Overflown" is judged at the planned nodes only (minimum node distance <= 5 m): between two
    nodes the path can pass closer, as the thesis itself notes in section 4.10.3.
  - >-
    Online planning (Fig. 4.9-4.12) is flown by `iceplan mpc` in a simulated world: the plant
    flies each plan's inputs with RK4 through the true model (drifting targets, wind) for one
    re-plan period, then the planner re-solves from the measured state, uncertainty states
    included, hot-started from the previous plan. A step whose solve fails or overruns its CPU
    budget flies the rest of the last good plan (a fallback) instead of stopping. The scenario
    files (mpc_*.yaml) list their parameters and the thesis's results in their comments.
  - >-
    Panels of Fig. 4.9 and 4.10: a = the first plan against the flown path, with the targets'
    tracks; b = distance from the flown UAV to each target against time (drawn to both the true
    and the last reported position). The thesis's distances in 4.10 are to the targets' "last
    known location", and its Fig. 4.9b is read the same way (its simulation knew only the updated
    positions), so their closest approaches are compared with iceplan's to the last reported
    position. Fig. 4.11 is one panel in the thesis (first plan, open-loop flight, flown path);
    fig4_11_mpc_distance is added to judge its "very far from any targets". Fig. 4.12 is an
    excerpt of Ipopt's log in the thesis; here it is the solve time and iteration count of every
    step, hot start against a cold start from the same state (--compare-cold).
  - >-
    The thesis moves Target 0 (berg-a) "2 meters north and 1 meter left" per second but names its
    drift "north-northeast"; east (+1 m/s) is used. The thesis states no CPU budget per solve:
    0.5 s (half the 1 s re-plan period) for Fig. 4.9 and 1.0 s for the others.

discussion: >-
  Every exact-Hessian row reaches Ipopt's "Optimal Solution Found", and every plan flies: the
  RK4 re-simulation stays within 0.2 m of the planned nodes for T <= 1 s, 2 m at T = 2 s and
  13 m at T = 5 s, the same trend as the thesis's Table 4.2 (the coarser the segments, the
  further the continuous flight drifts from the collocation nodes). Iteration counts are 1-3x
  the thesis's. This is expected, not a defect: the thesis ran Ipopt 3.8.1 with unstated
  details of its start point, and docs/formulation.md measured that a 1e-15 relative perturbation
  of the start moves Ipopt's count by up to 2x on this nonconvex NLP; iceplan's counts sit
  inside the range of the CasADi reference implementation of the same NLP (B2 377 vs 304,
  B9 258 vs 232, B12 733 vs 790, B14 590 vs 547, B15 903 vs 773).
  The rows that differ in kind are of two sorts. (1) BFGS (Table 4.3): the thesis's
  limited-memory runs stopped at merely acceptable points; Ipopt 3.11's L-BFGS reaches an optimal
  one on both rows, so the thesis's remark that BFGS "was often unable to find the optimal
  solution" does not reproduce with this Ipopt. (2) Local optima near the 5 m overflight line:
  Fig. 4.4a/b (parameters not given by the thesis; see the assumptions) find figure-8-like
  loops as the thesis does but one loop passes within 2-5 m of berg-b, which the thesis's did
  not; Fig. 4.7 passes 5.5 m and 8.5 m from the targets where the thesis says "(almost)
  directly above"; Fig. 4.8b circles the middle target as the thesis describes, but comes 7.6 m
  rather than overhead to the lower-left one. All of these are the same qualitative shapes with
  a different local optimum, which this nonconvex problem admits (docs/formulation.md: B9's
  objective ranges over 372k-471k under tiny perturbations); none is a failed solve.
  Online planning (Fig. 4.9-4.12, flown by `iceplan mpc`) always completes its flight: a step
  whose solve fails or overruns its CPU budget flies the rest of the last plan (or straight and
  level when there is none) and the log says so, so the thesis's crash of Fig. 4.12 cannot
  recur; iceplan's hot start also begins from the measured state with the uncertainty states
  included, which the thesis names as the cause of its 1e22-infeasible start point. Hot-started
  solves take a fraction of the iterations and time of a cold solve from the same state
  (fig4_12 draws both for every step), the thesis's finding for its first four steps. The first
  plan's inputs flown open loop in the 5 m/s wind end 150 m south of the plan's end, the
  thesis's 30 s x 5 m/s. The closest approaches are not the thesis's metres. The first plan is
  made before take-off without a CPU budget, and the hot-started re-solves need 13-24
  iterations at the median (37-63 at p95), far inside their budgets, so a flight no longer
  depends on how loaded the machine is; but, as the thesis itself says of Fig. 4.9 (4.10.3),
  near the targets a small change of the start point gives a completely different path, and
  berg-b's 22 m against the thesis's 5 m in Fig. 4.9 is one such path. Compare the shapes and
  magnitudes of these rows, not the metres; the predictive planner of "Beyond the thesis"
  below is what brings the UAV over the drifting bergs.
entries:
  # ---- 4.4 single target, quadratic distance ------------------------------------------------
  - id: fig4_1a
    source: Figure 4.1a, section 4.4
    caption: 30 sec. optimal path with quadratic distance minimizing to a single target
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: [path]
    thesis_says: >-
      "The optimal path resembles a "figure 8" shape, and passes over the target twice. It is seen
      that is more optimal for the flight to end directly on top of the target, than flying
      directly to it in the beginning. The path actually loops around the target at first, before
      it passes above it after about 17,5 seconds, and then again after 30 seconds."
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal
    thesis_overflown: {berg-a: true}

  - id: fig4_1b
    source: Figure 4.1b, section 4.4.1
    caption: Optimal path and path simulated with RK4 using inputs from optimal path
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: [path_vs_sim]
    thesis_says: >-
      "The two paths are quite similar. Some difference is expected as the collocation method is
      implicit, while the RK4 method is explicit, and they are of different order." RK4 step T/10.
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal

  - id: fig4_2a
    source: Figure 4.2a, section 4.4.1
    caption: Optimal UAV inputs for 30 sec flight with quadratic distance minimizing to a single target
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: [inputs]
    thesis_says: >-
      "The UAV is accelerating the first 5 seconds, and in the same time the speed is increasing.
      Both graphs for commanded bank angle and the UAV heading corresponds well to what is seen in
      the plotted path. First turning one way, then the other is seen in the "figure 8" shape of
      the path." All inputs within their bounds.
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal

  - id: fig4_2b
    source: Figure 4.2b, section 4.4.1
    caption: UAV speed and heading during 30 sec flight with quadratic distance minimizing to a single target
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: [states]
    thesis_says: >-
      "The UAV at first speeds up to fast minimize the distance to the target in the beginning of
      the flight. Then the UAV slows down in order to perform turns as tight as possible, in order
      to stay close to the target. For most of the flight the speed is 11.2 m/s which is the
      lowest allowed speed."
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal

  # ---- 4.5 step length ------------------------------------------------------------------------
  - id: fig4_3a
    source: Figure 4.3a, section 4.5
    caption: Optimal and simulated UAV path with shorter step length; T = 0.5
    scenario: scenarios/thesis/b01_quadratic_1target_t05.yaml
    b_row: B1
    kinds: [path_vs_sim]
    thesis_says: >-
      30 segments of T = 0.5 s, RK4 step h = 0.05 s: "the simulated path runs closer to the
      calculated optimal path. With T = 0.5 the deviation is approximately 1-2 meters at the
      final node."
    thesis_iterations: 145
    thesis_cpu_s: 0.421
    thesis_solution: optimal
    thesis_rk4_deviation_m: 2.0

  - id: fig4_3b
    source: Figure 4.3b, section 4.5
    caption: Optimal and simulated UAV path with longer step length; T = 2.0
    scenario: scenarios/thesis/b03_quadratic_1target_t2.yaml
    b_row: B3
    kinds: [path_vs_sim]
    thesis_says: >-
      "For T = 2 the difference between the optimal path and the simulated path is bigger. The
      difference does also grow bigger during the flight. The shape of the optimal path with the
      longer step length is more complicated, as the UAV has time to circle over the target ...
      the biggest deviation is approximately 20 meters."
    thesis_iterations: 266
    thesis_cpu_s: 0.857
    thesis_solution: optimal
    thesis_rk4_deviation_m: 20.0

  - id: table4_2_T0.5
    source: Table 4.2 row 1, section 4.5.2
    caption: 30 segments, T = 0.5 s
    scenario: scenarios/thesis/b01_quadratic_1target_t05.yaml
    b_row: B1
    kinds: []
    thesis_says: >-
      "Table 4.2 shows a clear trend that longer step lengths gives longer computational times."
    thesis_iterations: 145
    thesis_cpu_s: 0.421
    thesis_solution: optimal

  - id: table4_2_T1
    source: Table 4.2 row 2, section 4.5.2
    caption: 30 segments, T = 1.0 s
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: []
    thesis_says: >-
      The run of Fig. 4.1 / 4.2; longer step lengths give longer computational times.
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal

  - id: table4_2_T2
    source: Table 4.2 row 3, section 4.5.2
    caption: 30 segments, T = 2.0 s
    scenario: scenarios/thesis/b03_quadratic_1target_t2.yaml
    b_row: B3
    kinds: []
    thesis_says: >-
      The run of Fig. 4.3b; longer step lengths give longer computational times.
    thesis_iterations: 266
    thesis_cpu_s: 0.857
    thesis_solution: optimal

  - id: table4_2_T5
    source: Table 4.2 row 4, section 4.5.2
    caption: 30 segments, T = 5.0 s
    scenario: scenarios/thesis/b04_quadratic_1target_t5.yaml
    b_row: B4
    kinds: [path_vs_sim]
    thesis_says: >-
      The slowest row (no figure). "Because of the RK4 method used to generate the start point of
      the algorithm, longer steps will give more infeasible start point ... With longer step
      lengths, there will be time for the UAV to perform more and longer turns."
    thesis_iterations: 370
    thesis_cpu_s: 1.325
    thesis_solution: optimal

  # ---- 4.6 exact vs approximated Hessian --------------------------------------------------------
  - id: table4_3_1target_bfgs
    source: Table 4.3 row 1, section 4.6
    caption: 60 segments, T = 1.0 s, 1 target, BFGS, acceptable solution
    scenario: scenarios/thesis/b05q_quadratic_1target_s60_bfgs.yaml
    b_row: B5q
    kinds: [path]
    thesis_says: >-
      "For the simplest optimization; distance minimizing to a single target, using the BFGS
      approximation gave a little shorter CPU time. It was however often unable to find the
      optimal solution, and terminated at only acceptable points instead."
    thesis_iterations: 145
    thesis_cpu_s: 0.847
    thesis_solution: acceptable

  - id: table4_3_1target_exact
    source: Table 4.3 row 2, section 4.6
    caption: 60 segments, T = 1.0 s, 1 target, exact Hessian, optimal solution
    scenario: scenarios/thesis/b05_quadratic_1target_s60_exact.yaml
    b_row: B5
    kinds: [path]
    thesis_says: >-
      Exact Hessian, optimal solution; slightly slower than BFGS for a single target.
    thesis_iterations: 307
    thesis_cpu_s: 1.567
    thesis_solution: optimal

  - id: table4_3_4targets_bfgs
    source: Table 4.3 row 3, section 4.6
    caption: 60 segments, T = 1.0 s, 4 targets, BFGS, acceptable solution
    scenario: scenarios/thesis/b06q_quadratic_4targets_bfgs.yaml
    b_row: B6q
    kinds: [path]
    thesis_says: >-
      "For more complex optimization problem, such as multiple targets ... an exact Hessian was
      necessary to find the optimal point, and it was also able to find the optimal point with
      much fewer iterations than the BFGS. ... In the acceptable solutions, the paths tended to go
      a bit to the side of the targets, instead of directly across them."
    thesis_iterations: 644
    thesis_cpu_s: 4.103
    thesis_solution: acceptable

  - id: table4_3_4targets_exact
    source: Table 4.3 row 4, section 4.6
    caption: 60 segments, T = 1.0 s, 4 targets, exact Hessian, optimal solution
    scenario: scenarios/thesis/b06_quadratic_4targets_exact.yaml
    b_row: B6
    kinds: []
    thesis_says: >-
      Exact Hessian, optimal solution in about half the iterations of BFGS (the run of Fig. 4.5a).
    thesis_iterations: 306
    thesis_cpu_s: 1.530
    thesis_solution: optimal

  # ---- 4.8 multiple targets, distance minimizing ------------------------------------------------
  - id: fig4_4a
    source: Figure 4.4a, section 4.8.1
    caption: Minimizing quadratic distance to 2 targets
    scenario: scenarios/thesis/fig4_4a_quadratic_2targets.yaml
    b_row: null
    kinds: [path]
    thesis_says: >-
      Neither objective made it beneficial to fly above a target in the beginning of the flight.
      "The quadratic distance minimization in fig. 4.4a and the norm distance minimizer, fig. 4.4b
      both finds a "figure 8" shape optimal, but flown in opposite directions. In both cases the
      UAV circles around the targets, instead of passing directly above it."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_overflown: {berg-a: false, berg-b: false}
    thesis_overflown_count: 0

  - id: fig4_4b
    source: Figure 4.4b, section 4.8.1
    caption: Minimizing Distance Norm to 2 targets
    scenario: scenarios/thesis/fig4_4b_norm_2targets.yaml
    b_row: null
    kinds: [path]
    thesis_says: >-
      A "figure 8" shape, flown in the opposite direction to Fig. 4.4a; "the UAV circles around
      the targets, instead of passing directly above it."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_overflown: {berg-a: false, berg-b: false}
    thesis_overflown_count: 0

  - id: fig4_4c
    source: Figure 4.4c, section 4.8.1
    caption: Minimizing Exponential Distance Norm to 2 targets
    scenario: scenarios/thesis/fig4_4c_exponential_2targets.yaml
    b_row: null
    kinds: [path]
    thesis_says: >-
      "Significantly different. It is seen that it has found it optimal to first fly towards the
      second target, and then fly directly above the southernmost target twice. ... it was found
      more beneficial to pass the same target twice, than fly above both targets." "Only with the
      exponential functions were a single target flown above."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_overflown_count: 1

  - id: fig4_5a
    source: Figure 4.5a, section 4.8.2
    caption: Minimizing quadratic distance to 4 targets
    scenario: scenarios/thesis/b06_quadratic_4targets_exact.yaml
    b_row: B6
    kinds: [path]
    thesis_says: >-
      "The most obvious is that all paths are much closer to visiting all targets when there's 4
      than 2 of them." "Considering that it is wanted that a optimal path passes directly above
      all targets, none of these were perfect results."
    thesis_iterations: 306
    thesis_cpu_s: 1.530
    thesis_solution: optimal

  - id: fig4_5b
    source: Figure 4.5b, section 4.8.2
    caption: Minimizing Distance Norm to 4 targets
    scenario: scenarios/thesis/b07_norm_4targets.yaml
    b_row: B7
    kinds: [path]
    thesis_says: >-
      Much closer to visiting all targets than with 2 targets, but "none of these were perfect
      results".
    thesis_iterations: 258
    thesis_cpu_s: 1.139
    thesis_solution: optimal

  - id: fig4_5c
    source: Figure 4.5c, section 4.8.2
    caption: Minimizing Exponential Distance Norm to 4 targets
    scenario: scenarios/thesis/b08_exponential_4targets.yaml
    b_row: B8
    kinds: [path]
    thesis_says: >-
      Much closer to visiting all targets than with 2 targets, but "none of these were perfect
      results".
    thesis_iterations: 176
    thesis_cpu_s: 0.820
    thesis_solution: optimal

  - id: table4_4_exponential
    source: Table 4.4 row 1, section 4.8.4
    caption: 60 segments, T = 1 s, 4 targets, exact Hessian, exponential
    scenario: scenarios/thesis/b08_exponential_4targets.yaml
    b_row: B8
    kinds: []
    thesis_says: >-
      The fastest of the three distance minimizers (the run of Fig. 4.5c).
    thesis_iterations: 176
    thesis_cpu_s: 0.820
    thesis_solution: optimal

  - id: table4_4_norm
    source: Table 4.4 row 2, section 4.8.4
    caption: 60 segments, T = 1 s, 4 targets, exact Hessian, norm
    scenario: scenarios/thesis/b07_norm_4targets.yaml
    b_row: B7
    kinds: []
    thesis_says: >-
      The run of Fig. 4.5b.
    thesis_iterations: 258
    thesis_cpu_s: 1.139
    thesis_solution: optimal

  - id: table4_4_quadratic
    source: Table 4.4 row 3, section 4.8.4
    caption: 60 segments, T = 1 s, 4 targets, exact Hessian, quadratic
    scenario: scenarios/thesis/b06_quadratic_4targets_exact.yaml
    b_row: B6
    kinds: []
    thesis_says: >-
      "It is noted that optimizing the simplest objective function took the longest time to
      calculate." (the run of Fig. 4.5a)
    thesis_iterations: 306
    thesis_cpu_s: 1.530
    thesis_solution: optimal

  # ---- 4.9 minimizing information uncertainty ---------------------------------------------------
  - id: fig4_6a
    source: Figure 4.6a, section 4.9.1
    caption: Surveillance of a target, minimizing uncertainty (path)
    scenario: scenarios/thesis/b09_uncertainty_1target.yaml
    b_row: B9
    kinds: [path]
    thesis_says: >-
      "The UAV path leads almost directly to the target and circles back to it, as opposed to the
      distance minimizations in figs 4.1a and 4.3a where the path "looped around" the target at
      first." The UAV accelerates at maximum at first, then decelerates to minimum speed before
      reaching the target; it passes above the target after 10 s and, as the uncertainty rises
      again, visits it once again.
    thesis_iterations: 102
    thesis_cpu_s: 0.366
    thesis_solution: optimal
    thesis_overflown: {berg-a: true}

  - id: fig4_6b
    source: Figure 4.6b, section 4.9.1
    caption: Surveillance of a target, minimizing uncertainty (uncertainty)
    scenario: scenarios/thesis/b09_uncertainty_1target.yaml
    b_row: B9
    kinds: [uncertainty]
    thesis_says: >-
      "Because of the gamma part the uncertainty rises in the beginning. ... the uncertainty rises
      slower as the UAV comes closer to the target, until the uncertainty flattens, and starts to
      decrease after 6 seconds. At that point the UAV is approximately in position (80,70). After
      10 seconds, the UAV passes above the target, and the uncertainty starts to rise."
    thesis_iterations: 102
    thesis_cpu_s: 0.366
    thesis_solution: optimal

  - id: fig4_7a
    source: Figure 4.7a, section 4.9.2
    caption: Surveillance of two targets, minimizing uncertainty (path)
    scenario: scenarios/thesis/fig4_7_uncertainty_2targets.yaml
    b_row: null
    kinds: [path]
    thesis_says: >-
      "Also with two targets the optimal path passes (almost) directly above the two targets. The
      last node of the path is only a few meters away from the target." "The UAV first flies close
      to the first target, reducing the uncertainty there, before flying to the second target, and
      then back again to the first."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_overflown: {berg-a: true, berg-b: true}

  - id: fig4_7b
    source: Figure 4.7b, section 4.9.2
    caption: Surveillance of two targets, minimizing uncertainty (uncertainties)
    scenario: scenarios/thesis/fig4_7_uncertainty_2targets.yaml
    b_row: null
    kinds: [uncertainty]
    thesis_says: >-
      The uncertainties increase when the UAV is far from a target or heading away from it, and
      are reduced as it closes in; "the two uncertainty graphs oscillate as the UAV is close or
      distant, and they are a bit "phase shifted"", since the UAV alternates between the targets.
    thesis_iterations: null
    thesis_cpu_s: null

  - id: fig4_8a
    source: Figure 4.8a, section 4.9.3
    caption: Surveillance of grids, minimizing uncertainty (2x2 grid)
    scenario: scenarios/thesis/b14_uncertainty_4targets_s60.yaml
    b_row: B14
    kinds: [path]
    thesis_says: >-
      "The optimal path ... takes on a "sideways figure 8" shape, where all targets are closely
      flown by at least twice. The flight ends in the south-eastern node, which is visited three
      times. Again it is seen that the optimal goes almost straight towards the target closest to
      the UAV start point, before entering a circling pattern where all targets are visited in
      turns."
    thesis_iterations: 243
    thesis_cpu_s: 2.239
    thesis_solution: optimal
    thesis_overflown: {t00: true, t01: true, t10: true, t11: true}

  - id: fig4_8b
    source: Figure 4.8b, section 4.9.3
    caption: Surveillance of grids, minimizing uncertainty (3x3 grid)
    scenario: scenarios/thesis/b15_uncertainty_9targets.yaml
    b_row: B15
    kinds: [path]
    thesis_says: >-
      "The path starts out with something similar to a "letter s" shape along the rows of targets
      without passing above them. After reaching the point closest to the top right node, it
      circles around the middle target. The path only comes close to the lower left and middle
      target, and the lower right target is not closed in on at all." The lower-left target,
      closest to the start, "was in most cases flown above when the path entered the grid area."
    thesis_iterations: 332
    thesis_cpu_s: 6.642
    thesis_solution: optimal
    thesis_overflown: {t00: true, t01: false, t02: false, t10: false, t12: false,
                       t20: false, t21: false, t22: false}

  - id: table4_5_1target_k0.05
    source: Table 4.5 row 1, section 4.9.6
    caption: 30 segments, 1 target, W_u = 100, W_a = 10, W_r = 1, k = 0.05, gamma = 100
    scenario: scenarios/thesis/b09_uncertainty_1target.yaml
    b_row: B9
    kinds: []
    thesis_says: >-
      The run of Fig. 4.6.
    thesis_iterations: 102
    thesis_cpu_s: 0.366
    thesis_solution: optimal

  - id: table4_5_2targets_k0.03
    source: Table 4.5 row 2, section 4.9.6
    caption: 30 segments, 2 targets, W_u = 100, W_a = 10, W_r = 1, k = 0.03, gamma = 100
    scenario: scenarios/thesis/b10_uncertainty_2targets_k003.yaml
    b_row: B10
    kinds: [path]
    thesis_says: >-
      No figure. "See entries 2 and 3 in the table, how changing only k from 0.03 to 0.02
      increases CPU time with 0.4 seconds."
    thesis_iterations: 134
    thesis_cpu_s: 0.645
    thesis_solution: optimal

  - id: table4_5_2targets_k0.02
    source: Table 4.5 row 3, section 4.9.6
    caption: 30 segments, 2 targets, W_u = 100, W_a = 10, W_r = 1, k = 0.02, gamma = 100
    scenario: scenarios/thesis/b11_uncertainty_2targets_k002.yaml
    b_row: B11
    kinds: [path]
    thesis_says: >-
      No figure; slower than row 2 by 0.4 CPU s from changing k alone. With lower gamma and k the
      paths for one or two targets "tended to circle around the targets, much as in figures 4.4a
      and 4.4b, instead of flying directly above them" (section 4.9.4).
    thesis_iterations: 247
    thesis_cpu_s: 1.047
    thesis_solution: optimal

  - id: table4_5_2targets_k0.02_S60
    source: Table 4.5 row 4, section 4.9.6
    caption: 60 segments, 2 targets, W_u = 100, W_a = 10, W_r = 1, k = 0.02, gamma = 100
    scenario: scenarios/thesis/b12_uncertainty_2targets_k002_s60.yaml
    b_row: B12
    kinds: [path]
    thesis_says: >-
      No figure.
    thesis_iterations: 266
    thesis_cpu_s: 1.799
    thesis_solution: optimal

  - id: table4_5_4targets_S30
    source: Table 4.5 row 5, section 4.9.6
    caption: 30 segments, 2x2 grid, W_u = 10, W_a = 1, W_r = 0.1, k = 0.02, gamma = 100
    scenario: scenarios/thesis/b13_uncertainty_4targets_s30.yaml
    b_row: B13
    kinds: [path]
    thesis_says: >-
      No figure. The uncertainty model makes the problem larger ((4+2+4) x 61 = 610 variables for
      60 segments against 366 for distance minimizing) and generally slower.
    thesis_iterations: 90
    thesis_cpu_s: 0.495
    thesis_solution: optimal

  - id: table4_5_4targets_S60
    source: Table 4.5 row 6, section 4.9.6
    caption: 60 segments, 2x2 grid, W_u = 10, W_a = 1, W_r = 0.1, k = 0.02, gamma = 100
    scenario: scenarios/thesis/b14_uncertainty_4targets_s60.yaml
    b_row: B14
    kinds: []
    thesis_says: >-
      The run of Fig. 4.8a; 2.239 s against 0.820 s for distance minimizing with 4 targets.
    thesis_iterations: 243
    thesis_cpu_s: 2.239
    thesis_solution: optimal

  - id: table4_5_9targets
    source: Table 4.5 row 7, section 4.9.6
    caption: 60 segments, 3x3 grid, W_u = 10, W_a = 1, W_r = 0.1, k = 0.03, gamma = 150
    scenario: scenarios/thesis/b15_uncertainty_9targets.yaml
    b_row: B15
    kinds: []
    thesis_says: >-
      The run of Fig. 4.8b; the slowest offline run of the thesis.
    thesis_iterations: 332
    thesis_cpu_s: 6.642
    thesis_solution: optimal

  # ---- 4.10 online planning: updated target info ---------------------------------------------
  - id: fig4_9a
    source: Figure 4.9a, section 4.10.2
    caption: NMPC updating path and target every second (first plan and flown path)
    scenario: scenarios/thesis/mpc_targets_1s.yaml
    b_row: null
    kinds: [mpc_path]
    thesis_says: >-
      "The flewn path is almost identical to the first calculated for first 8 seconds, but after
      that, they differ." After first passing Target 0 the smooth "figure 8" does not appear:
      "the path does a left-right-left turn, while flying in parallel with both targets, as if it
      keeps changing mind"; a smooth turn after 12-13 s when it crosses Target 1's track, then
      "indecisive" again at 25 s.
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_closest:
      berg-a: {m: 10.0, t_s: 8.0, to: reported}
      berg-b: {m: 5.0, t_s: 13.0, to: reported}

  - id: fig4_9b
    source: Figure 4.9b, section 4.10.3
    caption: NMPC updating path and target every second (distance to the targets)
    scenario: scenarios/thesis/mpc_targets_1s.yaml
    b_row: null
    kinds: [mpc_distance]
    thesis_says: >-
      "The flown path does not come very close to any of the targets. The closest it gets to
      Target 0 is approximately 10 meters, after 8 seconds flight. ... The flown path is closer to
      Target 1, as the distance is down to 5 meters after 13 seconds" (lower between the nodes).
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_closest:
      berg-a: {m: 10.0, t_s: 8.0, to: reported}
      berg-b: {m: 5.0, t_s: 13.0, to: reported}

  - id: fig4_10a
    source: Figure 4.10a, section 4.10.6
    caption: NMPC updating path and targets every 10th second (first plan and flown path)
    scenario: scenarios/thesis/mpc_targets_10s.yaml
    b_row: null
    kinds: [mpc_path]
    thesis_says: >-
      "Here, the UAV is given more time to close in on the targets before the path is
      recalculated. It is in figure 4.10a seen that the UAV comes as close as 2 meters away from
      the last known location of both targets." "Because the path is updated more slowly, the
      flown UAV path is more smooth than the flown path in the example with updates every second."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_closest:
      berg-a: {m: 2.0, t_s: 23.0, to: reported}
      berg-b: {m: 2.0, t_s: 13.0, to: reported}

  - id: fig4_10b
    source: Figure 4.10b, section 4.10.6
    caption: NMPC updating path and targets every 10th second (distance to the targets)
    scenario: scenarios/thesis/mpc_targets_10s.yaml
    b_row: null
    kinds: [mpc_distance]
    thesis_says: >-
      Closest to Target 1 after 13 s, 2 m from its last known position, but that report is 3 s
      old: the iceberg "could be as much as 2 + 3 x 2.8 = 10.4 meters away"; closest to Target 0's
      last known position after 23 s (2 m; worst case 8.78 m from the iceberg). "The worst case
      minimum distance to the targets were quite similar when updating position every 1 and 10
      seconds."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_closest:
      berg-a: {m: 2.0, t_s: 23.0, to: reported}
      berg-b: {m: 2.0, t_s: 13.0, to: reported}

  # ---- 4.10.7 online planning against wind ------------------------------------------------------
  - id: fig4_11
    source: Figure 4.11, section 4.10.7
    caption: "Wind disturbance: NMPC updating path every 2nd second"
    scenario: scenarios/thesis/mpc_wind.yaml
    b_row: null
    kinds: [mpc_path, mpc_distance]
    thesis_says: >-
      The first plan has "the now familiar "figure 8" shape, passing directly above both
      targets"; its inputs flown in the wind end "30 s * 5 m/s = 150 m south of where it is
      supposed to end". The NMPC path follows the first plan (a little further south) while
      Target 0 is the closer, goes close to Target 0, then to Target 1, turns wide in the wind:
      "the last 22 seconds of the flight is very different from the originally calculated path.
      The flown path is very far from any targets, where it is unable to reduce the information
      uncertainty."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_open_loop_end_offset_m: 150.0
    thesis_overflown: {berg-a: false}   # "goes close to Target 0"; how close to Target 1: not said

  # ---- 4.11 hot start ---------------------------------------------------------------------------
  - id: fig4_12
    source: Figure 4.12, section 4.11
    caption: Development in computational times with Hot Start MPC
    scenario: scenarios/thesis/mpc_hotstart.yaml
    b_row: null
    kinds: [mpc_solve]
    thesis_says: >-
      "The calculation times and number of iteration drops significantly after the first
      iteration of the MPC controller. The first NLP is solved in about a second, the next in 0.7,
      then 0.35 and then 0.174 second is the lowest. However, after the fifth optimization, the
      start point for the next optimization became very infeasible" (primal infeasibility about
      1e22: the start node's uncertainty states were not updated) and, after 3000 iterations
      without a solution, "the MPC controller crashed."
    thesis_iterations: null
    thesis_cpu_s: null
    thesis_solve_s: [1.0, 0.7, 0.35, 0.174]
    thesis_crashed_after_steps: 5

  # ---- 4.12 comparison with fmincon (the IPOPT rows only) ----------------------------------------
  - id: table4_6_ipopt_S30
    source: Table 4.6 row 2, section 4.12
    caption: IPOPT, 30 segments, T = 1, 1 target (fmincon took 13.980 s)
    scenario: scenarios/thesis/b02_quadratic_1target_t1.yaml
    b_row: B2
    kinds: []
    thesis_says: >-
      "IPOPT is significantly faster; about 20 times faster with 30 segments." "The UAV is
      accelerating towards the target, before it slows down and enters a "figure 8" circling
      pattern at the minimum speed."
    thesis_iterations: 193
    thesis_cpu_s: 0.733
    thesis_solution: optimal

  - id: table4_6_ipopt_S60
    source: Table 4.6 row 4, section 4.12
    caption: IPOPT, 60 segments, T = 1, 1 target (fmincon took 250.000 s)
    scenario: scenarios/thesis/b05_quadratic_1target_s60_exact.yaml
    b_row: B5
    kinds: []
    thesis_says: >-
      "About 160 times faster with 60 segments"; IPOPT's time only doubles from 30 to 60 segments.
    thesis_iterations: 307
    thesis_cpu_s: 1.567
    thesis_solution: optimal
