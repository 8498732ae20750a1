format: brlv-scene
version: 1
name: vertical_ladder
seed: null
params: {rung_spacing: 0.2, n_rungs: 20, ladder_distance: 0.45, rung_radius: 0.02, rail_y: 0.25, rail_radius: 0.025,
  rail_extension: 1.0, foot_y: 0.1, hand_y: 0.15, foot_tilt_deg: 15.0, hand_tilt_deg: 45.0, foot_setback: 0.05,
  climb_steps: 5, balance_hand_height: 1.05, mu: 0.3, mu_z: 0.1, contact_half_size: 0.05,
  rung_cop_half_length: null}
planner: {alpha: 1.4, beta: 1.0, gamma: 1.0, torque_scale: 0.7}
target_direction: [0.0, 0.0, 1.0]
goal: {height: 1.0}
stances:
  start: {left_foot: floor/left/0, right_foot: floor/right/0}
  balance: {right_foot: rung1/right/b, right_hand: rung6/right_hand/h, left_hand: rung6/left_hand/h}
limits:
  foot:
    mu_xy: 0.3
    mu_z: 0.1
    l_x: 0.05
    l_y: 0.05
    bilateral: false
    f0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    f_cst: [0.0, 0.0, 500.0, 0.0, 0.0, 0.0]
  hand:
    mu_xy: 0.3
    mu_z: 0.1
    l_x: 0.05
    l_y: 0.05
    bilateral: false
    f0: [50.0, 50.0, 50.0, 10.0, 10.0, 10.0]
    f_cst: [0.0, 0.0, 50.0, 0.0, 0.0, 0.0]
bodies:
- shape: box
  size: [6.0, 6.0, 0.1]
  position: [0.5, 0.0, -0.05]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: floor
- shape: cylinder
  radius: 0.025
  length: 5.0
  position: [0.45, 0.25, 2.5]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: rail_left
- shape: cylinder
  radius: 0.025
  length: 5.0
  position: [0.45, -0.25, 2.5]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: rail_right
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 0.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung1
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 0.4]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung2
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 0.6000000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung3
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 0.8]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung4
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 1.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung5
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 1.2000000000000002]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung6
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 1.4000000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung7
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 1.6]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung8
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 1.8]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung9
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 2.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung10
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 2.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung11
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 2.4000000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung12
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 2.6]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung13
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 2.8000000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung14
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 3.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung15
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 3.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung16
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 3.4000000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung17
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 3.6]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung18
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 3.8000000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung19
- shape: cylinder
  radius: 0.02
  length: 0.5
  position: [0.45, 0.0, 4.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: rung20
candidates:
- name: floor/left/0
  kind: floor
  variant: ''
  limbs: [left_foot]
  position: [0.0, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.105, 0.065]
  limits: foot
  body: 0
- name: floor/right/0
  kind: floor
  variant: ''
  limbs: [right_foot]
  position: [0.0, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.105, 0.065]
  limits: foot
  body: 0
- name: rung1/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 0.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 0.21931851652578138]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 0.21931851652578138]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 0.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 0.21931851652578138]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 0.21931851652578138]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 3
  limb_offset: [-0.05, 0.0]
- name: rung1/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 0.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung1/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.21414213562373097]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung1/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.18585786437626906]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung1/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 0.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung1/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.21414213562373097]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung1/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.18585786437626906]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 3
- name: rung2/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 0.42000000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 0.4193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 0.4193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 0.42000000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 0.4193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 0.4193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 4
  limb_offset: [-0.05, 0.0]
- name: rung2/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 0.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung2/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung2/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.38585786437626907]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung2/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 0.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung2/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung2/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.38585786437626907]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: rung3/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 0.6200000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 0.6193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 0.6193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 0.6200000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 0.6193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 0.6193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 5
  limb_offset: [-0.05, 0.0]
- name: rung3/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 0.6000000000000001]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung3/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung3/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.5858578643762692]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung3/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 0.6000000000000001]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung3/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung3/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.5858578643762692]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 5
- name: rung4/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 0.8200000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 0.8193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 0.8193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 0.8200000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 0.8193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 0.8193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 6
  limb_offset: [-0.05, 0.0]
- name: rung4/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 0.8]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung4/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.814142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung4/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.7858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung4/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 0.8]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung4/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.814142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung4/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.7858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 6
- name: rung5/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 1.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 1.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 1.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 1.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 1.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 1.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 7
  limb_offset: [-0.05, 0.0]
- name: rung5/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 1.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung5/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung5/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 0.9858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung5/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 1.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung5/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung5/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 0.9858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rung6/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 1.2200000000000002]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 1.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 1.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 1.2200000000000002]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 1.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 1.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 8
  limb_offset: [-0.05, 0.0]
- name: rung6/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 1.2000000000000002]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung6/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.2141421356237312]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung6/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.1858578643762692]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung6/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 1.2000000000000002]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung6/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.2141421356237312]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung6/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.1858578643762692]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rung7/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 1.4200000000000002]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 1.4193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 1.4193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 1.4200000000000002]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 1.4193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 1.4193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 9
  limb_offset: [-0.05, 0.0]
- name: rung7/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 1.4000000000000001]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung7/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.4141421356237311]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung7/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.3858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung7/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 1.4000000000000001]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung7/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.4141421356237311]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung7/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.3858578643762691]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 9
- name: rung8/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 1.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 1.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 1.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 1.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 1.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 1.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 10
  limb_offset: [-0.05, 0.0]
- name: rung8/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 1.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung8/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung8/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung8/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 1.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung8/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung8/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 10
- name: rung9/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 1.82]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 1.8193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 1.8193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 1.82]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 1.8193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 1.8193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 11
  limb_offset: [-0.05, 0.0]
- name: rung9/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 1.8]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung9/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.814142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung9/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.785857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung9/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 1.8]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung9/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.814142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung9/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.785857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 11
- name: rung10/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 2.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 2.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 2.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 2.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 2.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 2.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 12
  limb_offset: [-0.05, 0.0]
- name: rung10/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 2.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung10/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung10/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 1.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung10/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 2.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung10/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung10/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 1.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 12
- name: rung11/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 2.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 2.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 2.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 2.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 2.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 2.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 13
  limb_offset: [-0.05, 0.0]
- name: rung11/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 2.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung11/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.214142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung11/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.185857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung11/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 2.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung11/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.214142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung11/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.185857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 13
- name: rung12/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 2.4200000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 2.419318516525782]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 2.419318516525782]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 2.4200000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 2.419318516525782]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 2.419318516525782]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 14
  limb_offset: [-0.05, 0.0]
- name: rung12/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 2.4000000000000004]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung12/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.4141421356237314]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung12/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.3858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung12/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 2.4000000000000004]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung12/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.4141421356237314]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung12/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.3858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 14
- name: rung13/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 2.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 2.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 2.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 2.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 2.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 2.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 15
  limb_offset: [-0.05, 0.0]
- name: rung13/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 2.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung13/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung13/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung13/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 2.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung13/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung13/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 15
- name: rung14/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 2.8200000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 2.8193185165257817]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 2.8193185165257817]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 2.8200000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 2.8193185165257817]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 2.8193185165257817]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 16
  limb_offset: [-0.05, 0.0]
- name: rung14/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 2.8000000000000003]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung14/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.8141421356237313]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung14/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.7858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung14/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 2.8000000000000003]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung14/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.8141421356237313]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung14/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.7858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 16
- name: rung15/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 3.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 3.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 3.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 3.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 3.0193185165257814]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 3.0193185165257814]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 17
  limb_offset: [-0.05, 0.0]
- name: rung15/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 3.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung15/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung15/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 2.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung15/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 3.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung15/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung15/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 2.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 17
- name: rung16/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 3.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 3.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 3.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 3.22]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 3.2193185165257816]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 3.2193185165257816]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 18
  limb_offset: [-0.05, 0.0]
- name: rung16/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 3.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung16/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.214142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung16/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.185857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung16/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 3.2]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung16/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.214142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung16/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.185857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 18
- name: rung17/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 3.4200000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 3.419318516525782]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 3.419318516525782]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 3.4200000000000004]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 3.419318516525782]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 3.419318516525782]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 19
  limb_offset: [-0.05, 0.0]
- name: rung17/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 3.4000000000000004]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung17/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.4141421356237314]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung17/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.3858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung17/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 3.4000000000000004]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung17/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.4141421356237314]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung17/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.3858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 19
- name: rung18/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 3.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 3.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 3.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 3.62]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 3.6193185165257815]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 3.6193185165257815]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 20
  limb_offset: [-0.05, 0.0]
- name: rung18/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 3.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung18/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung18/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung18/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 3.6]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung18/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.614142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung18/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.585857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 20
- name: rung19/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 3.8200000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 3.8193185165257817]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 3.8193185165257817]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 3.8200000000000003]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 3.8193185165257817]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 3.8193185165257817]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 21
  limb_offset: [-0.05, 0.0]
- name: rung19/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 3.8000000000000003]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung19/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.8141421356237313]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung19/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.7858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung19/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 3.8000000000000003]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung19/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.8141421356237313]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung19/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.7858578643762693]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 21
- name: rung20/left/a
  kind: rung
  variant: a
  limbs: [left_foot]
  position: [0.45, 0.1, 4.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/left/b
  kind: rung
  variant: b
  limbs: [left_foot]
  position: [0.4448236190979496, 0.1, 4.019318516525781]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/left/c
  kind: rung
  variant: c
  limbs: [left_foot]
  position: [0.4551763809020504, 0.1, 4.019318516525781]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/right/a
  kind: rung
  variant: a
  limbs: [right_foot]
  position: [0.45, -0.1, 4.02]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/right/b
  kind: rung
  variant: b
  limbs: [right_foot]
  position: [0.4448236190979496, -0.1, 4.019318516525781]
  rotation:
  - [0.9659258262890682, 0.0, -0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [0.25881904510252074, -0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/right/c
  kind: rung
  variant: c
  limbs: [right_foot]
  position: [0.4551763809020504, -0.1, 4.019318516525781]
  rotation:
  - [0.9659258262890682, -0.0, 0.25881904510252074]
  - [0.0, 1.0, 0.0]
  - [-0.25881904510252074, 0.0, 0.9659258262890683]
  half_extents: [0.02, 0.08]
  limits: foot
  body: 22
  limb_offset: [-0.05, 0.0]
- name: rung20/left_hand/h
  kind: rung
  variant: h
  limbs: [left_hand]
  position: [0.43, 0.15, 4.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
- name: rung20/left_hand/u
  kind: rung
  variant: u
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 4.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
- name: rung20/left_hand/d
  kind: rung
  variant: d
  limbs: [left_hand]
  position: [0.43585786437626906, 0.15, 3.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
- name: rung20/right_hand/h
  kind: rung
  variant: h
  limbs: [right_hand]
  position: [0.43, -0.15, 4.0]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
- name: rung20/right_hand/u
  kind: rung
  variant: u
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 4.014142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
- name: rung20/right_hand/d
  kind: rung
  variant: d
  limbs: [right_hand]
  position: [0.43585786437626906, -0.15, 3.985857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 22
