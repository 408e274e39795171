% Rule-set tests for the shipped actions (rules/*.rules), plunit style. The plugin
% iras.dsl.pytest_plugin collects each test(...) block as a pytest item and runs it in a
% session with the kb facts, kb/goals.pl and the rules loaded.

shipped_actions([assemble, assemble_onto, fixture, locate, pickup, push, putdown, reclamp,
                 unfixture]).

test(the_shipped_actions) :-
    findall(N, action(N, _), Ns0), msort(Ns0, Ns),
    shipped_actions(Ns).

test(regrasp_is_not_an_action, fail) :-
    action(regrasp, _).

test(fixture_needs_the_fixture_available) :-
    precondition(fixture, [available(_, yes)]).

test(fixture_needs_the_object_held_with_a_fixture_grasp) :-
    precondition(fixture, _, [holding(O, G, _)], [member(G1, _)], [reachable(G2, _, _)]),
    G1 == G, G2 == G, var(O).

test(fixture_makes_the_fixture_unavailable) :-
    adds(fixture, available(F, no)),
    deletes(fixture, available(F2, yes)),
    var(F), var(F2).

test(fixture_releases_the_gripper) :-
    adds(fixture, gripper(open)),
    deletes(fixture, gripper(closed)).

test(fixture_carries_its_uncertainty_check) :-
    uncertainty_check(fixture, fixture, Args),
    length(Args, 4).

test(fixture_computes_placement_grasps_and_approach) :-
    findall(L, computes(fixture, L, _, _), Ls),
    length(Ls, 3),
    computes(fixture, _, [_PTm, _FTm, _Wo], fixture_pose(_, _, _, _, _, _)).

test(fixture_posts_same_pose_constraints) :-
    findall(C, geometric_constraint(fixture, C), [same_pose(_, _), same_pose(_, _)]).

test(fixture_variables_are_shared_between_rule_and_template) :-
    action_def(fixture, rule(Goal, [Id|_], _, _), template(Id2, Name, _, [Add|_], _)),
    Id == Id2,
    Goal = fixtured(O, F, C, P, FP),
    Name == fixture(O, F, C, P, FP),
    Add == Goal.

test(locate_is_the_sensory_request_for_located) :-
    satisfies(locate, located(_, _)),
    adds(locate, located(_, _)),
    \+ deletes(locate, _).

test(pickup_closes_the_gripper_on_a_grasp_of_the_object) :-
    satisfies(pickup, holding(_, _, _)),
    adds(pickup, gripper(closed)),
    precondition(pickup, [located(_, _)]),
    precondition(pickup, _, [gripper(open)], [member(_, _)], [reachable(_, _, _)]).

test(putdown_puts_on_the_table) :-
    satisfies(putdown, on_table(_, _)),
    deletes(putdown, holding(_, _, _)).

test(unfixture_frees_the_fixture) :-
    satisfies(unfixture, available(_, yes)),
    deletes(unfixture, fixtured(_, _, _, _, _)).

test(assemble_satisfies_the_section_vii_goal) :-
    goal(peg_in_hole, G),
    satisfies(assemble, G),
    adds(assemble, G).

test(assemble_uses_mate_reachable) :-
    precondition(assemble, _, [holding(peg, _, _)], _, [mate_reachable(_, _, _, _)]) -> true
    ; precondition(assemble, _, [holding(_, _, _)], _, [mate_reachable(_, _, _, _)]).

test(every_add_list_achieves_its_goal) :-
    forall(satisfies(N, G), adds(N, G)).

test(the_cell_has_a_clamp_with_a_seat) :-
    fixture(clamp),
    fixture_face(clamp, seat, [0.0, 0.0, 1.0], _).

test(the_peg_has_three_stable_poses) :-
    findall(P, stable_pose(peg, P), Ps),
    length(Ps, 3).

test(block_fixturing_faces_match_the_goal) :-
    contact_face_pairs(block, clamp, Pairs),
    goal(peg_in_hole, G),
    arg(8, G, contact_face_pairs(Pairs)).

test(initial_state_has_the_gripper_open) :-
    initial_state(peg_in_hole, S),
    memberchk(gripper(open), S),
    memberchk(available(clamp, yes), S).

test(reclamp_needs_the_part_clamped_and_the_gripper_open) :-
    precondition(reclamp, [fixtured(_, _, _, _, _), gripper(open)]),
    adds(reclamp, squared(_, _)).
