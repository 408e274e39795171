% Assembly goals (paper Sec. VII) as Prolog terms, and the initial state of each task.
%
% goal(Name, Goal): the top-level goal handed to the assembly task planner. The Sec. VII goal
% for the peg-in-hole assembly of Fig. 2(a): the peg is held by the gripper and mated into the
% block, which is fixtured in the clamp with the given contact face pairs
% (fixture face - object face, the order of kb/parts.toml [fixturing.block_in_clamp]).
% mate_faces lists the mating features (peg feature - block feature); mate_transform is the
% pose of the peg in the block frame, [x, y, z, roll, pitch, yaw] in metres and degrees, as
% kb/parts.toml [mates.peg_in_hole] block_from_peg (the form the geometry predicates take); mate_vector the insertion direction in
% the block frame.

goal(peg_in_hole,
     assembled(peg_in_hole_assembly,
               gripper_held_object(peg),
               fixtured_object(block),
               mate_faces([bottom-hole_bottom, side-hole_side]),
               mate_transform([0.0, 0.0, 0.022, 0.0, 0.0, 0.0]),
               mate_vector([0.0, 0.0, -1.0]),
               fixture(clamp),
               contact_face_pairs([seat-f6, fixed_jaw-f1]))).

% initial_state(Name, Facts): what holds before the plan starts. The parts lie somewhere on
% the table (thrown there; their poses are unknown until a sensory request locates them, so
% they are variables: the paper's pos_1 for the peg and pos_2 for the block), the gripper is
% open and the clamp is free.
initial_state(peg_in_hole,
              [gripper(open), available(clamp, yes), on_table(peg, _Pos1),
               on_table(block, _Pos2)]).

% goal_variable(Name, Variable, Meaning): the planning variables of Fig. 14, for reports.
goal_variable(peg_in_hole, grasp_1, 'grasp of the peg for the assembly').
goal_variable(peg_in_hole, grasp_2, 'grasp of the block for the fixture operation').
goal_variable(peg_in_hole, pos_1, 'initial pose of the peg').
goal_variable(peg_in_hole, pos_2, 'initial pose of the block').
goal_variable(peg_in_hole, fpos_0, 'pose of the block in the clamp before clamping (PTm)').
goal_variable(peg_in_hole, fpos_1, 'pose of the block after the clamp closes (FTm)').
