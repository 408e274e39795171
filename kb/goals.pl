% Assembly goals (paper Sec. VII) as Prolog terms, and the initial state of each task.
%
% goal(Name, Goal): the top-level goal handed to the assembly task planner. The Sec. VII goal
% for the peg-in-hole assembly of Fig. 2(a): the peg is held by the gripper and mated into the
% block, which is fixtured in the clamp with the given contact face pairs.
%
% Every goal of one mated pair has one form, mate_goal/3: its numbers and features are the kb's
% (kb/parts.toml [mates.*] and [fixturing.*] through iras.kb.facts), never repeated here.
% mate_faces lists the mating features (inserted feature - holder feature); mate_transform is
% the pose of the inserted part in the holder frame, [x, y, z, roll, pitch, yaw] in metres and
% degrees; mate_vector the insertion direction in the holder frame; contact_face_pairs the
% fixturing of the holder (fixture face - object face).

% mate_goal(+Mate, +Assembly, -Goal): the assembled/8 goal of the kb mate Mate, its holder
% fixtured as the kb's fixturing entry for it says.
mate_goal(Mate, Assembly,
          assembled(Assembly, gripper_held_object(Inserted), fixtured_object(Holder),
                    mate_faces(MateFaces), mate_transform(MateTm), mate_vector(MateVector),
                    fixture(Fixture), contact_face_pairs(ContactFacePairs))) :-
    mate_entry(Mate, Holder, Inserted, MateFaces, MateTm, MateVector),
    fixturing(_, Holder, Fixture, ContactFacePairs), !.

% mate_entry(+Mate, -Holder, -Inserted, -MateFaces, -MateTm, -MateVector): what the kb's
% [mates.Mate] entry gives a goal.
mate_entry(Mate, Holder, Inserted, MateFaces, MateTm, MateVector) :-
    mate(Mate, Holder, Inserted, _),
    mate_faces(Mate, MateFaces),
    mate_transform(Mate, MateTm),
    mate_vector(Mate, MateVector).

goal(peg_in_hole, Goal) :-
    mate_goal(peg_in_hole, peg_in_hole_assembly, Goal).

% two_pegs: the two-hole block fixtured, each peg in its own hole (the first is released after
% its insertion: the assemble action leaves the gripper open).
goal(two_pegs, (First, Second)) :-
    mate_goal(small_peg_in_hole, small_peg_assembly, First),
    mate_goal(large_peg_in_hole, large_peg_assembly, Second).

% chain_goal(+Mate, +Assembly, -Goal): the assembled/8 goal of a kb mate whose holder is itself
% mated, not fixtured (the lid onto the peg in the block): mated_object(Holder), and the
% fixturing of the part at the chain's foot.
chain_goal(Mate, Assembly,
           assembled(Assembly, gripper_held_object(Inserted), mated_object(Holder),
                     mate_faces(MateFaces), mate_transform(MateTm), mate_vector(MateVector),
                     fixture(Fixture), contact_face_pairs(ContactFacePairs))) :-
    mate_entry(Mate, Holder, Inserted, MateFaces, MateTm, MateVector),
    chain_foot(Holder, 0, Foot),
    fixturing(_, Foot, Fixture, ContactFacePairs), !.

% chain_foot(+Part, +Depth, -Foot): the fixtured part Part is mated onto, through its mates'
% holders (at most 8 deep: a kb whose mates run in a circle has no foot).
chain_foot(Part, _, Part) :- fixturing(_, Part, _, _), !.
chain_foot(Part, Depth, Foot) :-
    Depth < 8, mate(_, Holder, Part, _), D1 is Depth + 1, chain_foot(Holder, D1, Foot).

% chain3: the block fixtured, the peg in its hole, the lid put onto the peg (rules/examples/
% assembly.rules' chain, three parts long, in the cell).
goal(chain3, (First, Second)) :-
    mate_goal(peg_in_hole, peg_assembly, First),
    chain_goal(lid_on_peg, lid_assembly, Second).

% initial_state(Name, Facts): what holds before the plan starts. The parts lie somewhere on
% the table (thrown there; their poses are unknown until a sensory request locates them, so
% they are variables: the paper's pos_1 for the peg and pos_2 for the block), the gripper is
% open and the clamp is free.
initial_state(peg_in_hole,
              [gripper(open), available(clamp, yes), on_table(peg, _Pos1),
               on_table(block, _Pos2)]).
initial_state(chain3,
              [gripper(open), available(clamp, yes), on_table(peg, _Pos1),
               on_table(block, _Pos2), on_table(lid, _Pos3)]).
initial_state(two_pegs,
              [gripper(open), available(clamp, yes), on_table(small_peg, _Pos1),
               on_table(large_peg, _Pos2), on_table(twin_block, _Pos3)]).

% goal_variable(Name, Variable, Meaning): the planning variables of Fig. 14, for reports.
goal_variable(peg_in_hole, grasp_1, 'grasp of the peg for the assembly').
goal_variable(peg_in_hole, grasp_2, 'grasp of the block for the fixture operation').
goal_variable(peg_in_hole, pos_1, 'initial pose of the peg').
goal_variable(peg_in_hole, pos_2, 'initial pose of the block').
goal_variable(peg_in_hole, fpos_0, 'pose of the block in the clamp before clamping (PTm)').
goal_variable(peg_in_hole, fpos_1, 'pose of the block after the clamp closes (FTm)').
