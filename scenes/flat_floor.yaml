format: brlv-scene
version: 1
name: flat_floor
seed: null
params: {spacing: 0.15, n_back: 2, n_forward: 8, rows_per_side: 2, goal_distance: 0.6, mu: 0.3, mu_z: 0.1,
  contact_half_size: 0.05}
planner: {alpha: 1.4, beta: 1.0, gamma: 1.0, torque_scale: 0.4}
target_direction: [1.0, 0.0, 0.0]
goal: {height: 0.6}
stances:
  start: {left_foot: floor/x+0/y+1, right_foot: floor/x+0/y-1}
limits:
  foot:
    mu_xy: 0.3
    mu_z: 0.1
    l_x: 0.05
    l_y: 0.05
    bilateral: false
    f0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    f_cst: [0.0, 0.0, 500.0, 0.0, 0.0, 0.0]
bodies:
- shape: box
  size: [5.0, 5.0, 0.1]
  position: [0.0, 0.0, -0.05]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: floor
candidates:
- name: floor/x-2/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.3, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-2/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.3, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-2/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.3, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-2/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.3, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-1/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.15, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-1/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.15, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-1/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.15, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x-1/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [-0.15, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+0/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.0, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+0/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.0, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+0/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.0, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+0/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.0, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+1/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.15, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+1/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.15, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+1/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.15, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+1/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.15, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+2/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.3, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+2/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.3, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+2/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.3, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+2/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.3, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+3/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.44999999999999996, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+3/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.44999999999999996, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+3/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.44999999999999996, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+3/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.44999999999999996, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+4/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.6, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+4/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.6, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+4/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.6, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+4/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.6, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+5/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.75, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+5/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.75, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+5/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.75, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+5/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.75, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+6/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.8999999999999999, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+6/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.8999999999999999, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+6/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.8999999999999999, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+6/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [0.8999999999999999, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+7/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.05, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+7/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.05, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+7/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.05, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+7/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.05, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+8/y-2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.2, -0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+8/y-1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.2, -0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+8/y+1
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.2, 0.085, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
- name: floor/x+8/y+2
  kind: floor
  variant: ''
  limbs: [right_foot, left_foot]
  position: [1.2, 0.235, 0.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.075, 0.075]
  limits: foot
  body: 0
