format: brlv-scene
version: 1
name: car_entry
seed: null
params:
  step_height: 0.3
  sill_distance: 0.45
  sill_depth: 0.15
  sill_bottom: 0.1
  door_width: 1.0
  car_floor_height: 0.25
  car_floor_depth: 0.8
  car_floor_thickness: 0.1
  car_floor_rows: [0.4, 0.75]
  seat_height: 0.65
  seat_depth: 0.45
  bar_height: 1.4
  bar_radius: 0.02
  bar_spacing: 0.1
  hand_tilt_deg: 45.0
  foot_y: 0.1
  mu: 0.3
  mu_z: 0.1
  contact_half_size: 0.05
planner: {alpha: 1.4, beta: 1.0, gamma: 1.0, torque_scale: 0.4}
target_direction: [1.0, 0.0, 0.0]
goal:
  feet_on_kind: [car_floor]
stances:
  start: {left_foot: floor/left/0, right_foot: floor/right/0}
  goal: {left_foot: car_floor/left/0, right_foot: car_floor/right/0}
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
- shape: box
  size: [0.15, 1.0, 0.19999999999999998]
  position: [0.525, 0.0, 0.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: sill
- shape: box
  size: [0.8, 1.2, 0.1]
  position: [1.0, 0.0, 0.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: car_floor
- shape: box
  size: [0.45, 1.0, 0.4]
  position: [1.175, 0.0, 0.45]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: seat
- shape: cylinder
  radius: 0.02
  length: 1.0
  position: [0.525, 0.0, 1.4]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 6.123233995736766e-17, 1.0]
  - [0.0, -1.0, 6.123233995736766e-17]
  name: bar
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
- name: floor/left/1
  kind: floor
  variant: ''
  limbs: [left_foot]
  position: [0.15, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.105, 0.065]
  limits: foot
  body: 0
- name: floor/right/1
  kind: floor
  variant: ''
  limbs: [right_foot]
  position: [0.15, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.105, 0.065]
  limits: foot
  body: 0
- name: sill/left
  kind: sill
  variant: ''
  limbs: [left_foot]
  position: [0.525, 0.1, 0.3]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.1]
  limits: foot
  body: 1
- name: sill/right
  kind: sill
  variant: ''
  limbs: [right_foot]
  position: [0.525, -0.1, 0.3]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.1]
  limits: foot
  body: 1
- name: car_floor/left/0
  kind: car_floor
  variant: ''
  limbs: [left_foot]
  position: [0.74, 0.1, 0.25]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.1, 0.1]
  limits: foot
  body: 2
- name: car_floor/right/0
  kind: car_floor
  variant: ''
  limbs: [right_foot]
  position: [0.74, -0.1, 0.25]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.1, 0.1]
  limits: foot
  body: 2
- name: car_floor/left/1
  kind: car_floor
  variant: ''
  limbs: [left_foot]
  position: [0.8624999999999999, 0.1, 0.25]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.1, 0.1]
  limits: foot
  body: 2
- name: car_floor/right/1
  kind: car_floor
  variant: ''
  limbs: [right_foot]
  position: [0.8624999999999999, -0.1, 0.25]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.1, 0.1]
  limits: foot
  body: 2
- name: seat/left_hand
  kind: seat
  variant: ''
  limbs: [left_hand]
  position: [1.0, 0.2, 0.65]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.05]
  limits: hand
  body: 3
- name: seat/right_hand
  kind: seat
  variant: ''
  limbs: [right_hand]
  position: [1.0, -0.2, 0.65]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.05]
  limits: hand
  body: 3
- name: bar/0/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, -0.4, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/0/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.4, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/0/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.4, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/1/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, -0.30000000000000004, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/1/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.30000000000000004, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/1/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.30000000000000004, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/2/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, -0.2, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/2/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.2, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/2/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.2, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/3/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, -0.1, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/3/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.1, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/3/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -0.1, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/4/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, 0.0, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/4/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, -8.659560562354932e-19, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/4/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 8.659560562354932e-19, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/5/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, 0.1, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/5/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.1, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/5/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.1, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/6/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, 0.2, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/6/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.2, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/6/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.2, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/7/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, 0.30000000000000004, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/7/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.30000000000000004, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/7/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.30000000000000004, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/8/h
  kind: bar
  variant: h
  limbs: [right_hand, left_hand]
  position: [0.505, 0.4, 1.4]
  rotation:
  - [0.0, 0.0, -1.0]
  - [-1.0, -6.123233995736766e-17, -0.0]
  - [-6.123233995736766e-17, 1.0, -0.0]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/8/u
  kind: bar
  variant: u
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.4, 1.414142135623731]
  rotation:
  - [-2.132447157397431e-33, 0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, -4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, 0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
- name: bar/8/d
  kind: bar
  variant: d
  limbs: [right_hand, left_hand]
  position: [0.5108578643762691, 0.4, 1.385857864376269]
  rotation:
  - [2.132447157397431e-33, -0.7071067811865475, -0.7071067811865476]
  - [-1.0, -4.329780281177467e-17, 4.329780281177466e-17]
  - [-6.123233995736766e-17, 0.7071067811865476, -0.7071067811865475]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 4
