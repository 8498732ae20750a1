format: brlv-scene
version: 1
name: step_ladder
seed: null
params:
  slope_deg: 70.0
  rises: [0.2, 0.2, 0.2, 0.2, 0.2, 0.2]
  base_distance: 0.42
  tread_depth: 0.14
  tread_width: 0.6
  tread_thickness: 0.03
  foot_setback: 0.035
  foot_y: 0.1
  hand_setback: 0.03
  hand_y: 0.2
  rail_y: 0.33
  rail_radius: 0.02
  rail_extension: 1.0
  rail_spacing: 0.1
  rail_min_height: 0.35
  balance_hand_height: 1.15
  climb_steps: 2
  mu: 0.3
  mu_z: 0.1
  contact_half_size: 0.05
planner: {alpha: 1.4, beta: 1.0, gamma: 1.0, torque_scale: 0.4}
target_direction: [0.0, 0.0, 1.0]
goal: {height: 0.4}
stances:
  start: {left_foot: floor/left/0, right_foot: floor/right/0}
  balance: {right_foot: step1/right, right_hand: rail_right/10, left_hand: rail_left/10}
limits:
  foot:
    mu_xy: 0.3
    mu_z: 0.1
    l_x: 0.05
    l_y: 0.05
    bilateral: false
    f0: [0.0, 0.0, 0.0, 0.0, 0.0, 0.0]
    f_cst: [0.0, 0.0, 500.0, 0.0, 0.0, 0.0]
  foot_1:
    mu_xy: 0.3
    mu_z: 0.1
    l_x: 0.035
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
  size: [0.14, 0.6, 0.03]
  position: [0.5627940468532404, 0.0, 0.185]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step1
- shape: box
  size: [0.14, 0.6, 0.03]
  position: [0.6355880937064811, 0.0, 0.385]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step2
- shape: box
  size: [0.14, 0.6, 0.03]
  position: [0.7083821405597215, 0.0, 0.5850000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step3
- shape: box
  size: [0.14, 0.6, 0.03]
  position: [0.7811761874129621, 0.0, 0.785]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step4
- shape: box
  size: [0.14, 0.6, 0.03]
  position: [0.8539702342662026, 0.0, 0.985]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step5
- shape: box
  size: [0.14, 0.6, 0.03]
  position: [0.926764281119443, 0.0, 1.185]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  name: step6
- shape: cylinder
  radius: 0.02
  length: 2.319907543997489
  position: [0.8240069600354848, 0.33, 1.11]
  rotation:
  - [-0.9396926207859083, 0.0, 0.3420201433256688]
  - [0.0, -0.9999999999999999, 0.0]
  - [0.3420201433256688, 0.0, 0.9396926207859083]
  name: rail_left
- shape: cylinder
  radius: 0.02
  length: 2.319907543997489
  position: [0.8240069600354848, -0.33, 1.11]
  rotation:
  - [-0.9396926207859083, 0.0, 0.3420201433256688]
  - [0.0, -0.9999999999999999, 0.0]
  - [0.3420201433256688, 0.0, 0.9396926207859083]
  name: rail_right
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
- name: step1/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.5277940468532405, 0.1, 0.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 1
- name: step1/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.5277940468532405, -0.1, 0.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 1
- name: step1/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.5227940468532405, 0.2, 0.2]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 1
- name: step1/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.5227940468532405, -0.2, 0.2]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 1
- name: step2/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.600588093706481, 0.1, 0.4]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 2
- name: step2/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.600588093706481, -0.1, 0.4]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 2
- name: step2/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.595588093706481, 0.2, 0.4]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 2
- name: step2/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.595588093706481, -0.2, 0.4]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 2
- name: step3/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.6733821405597216, 0.1, 0.6000000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 3
- name: step3/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.6733821405597216, -0.1, 0.6000000000000001]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 3
- name: step3/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.6683821405597216, 0.2, 0.6000000000000001]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 3
- name: step3/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.6683821405597216, -0.2, 0.6000000000000001]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 3
- name: step4/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.7461761874129621, 0.1, 0.8]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 4
- name: step4/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.7461761874129621, -0.1, 0.8]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 4
- name: step4/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.7411761874129621, 0.2, 0.8]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 4
- name: step4/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.7411761874129621, -0.2, 0.8]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 4
- name: step5/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.8189702342662025, 0.1, 1.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 5
- name: step5/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.8189702342662025, -0.1, 1.0]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 5
- name: step5/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.8139702342662025, 0.2, 1.0]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 5
- name: step5/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.8139702342662025, -0.2, 1.0]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 5
- name: step6/left
  kind: step
  variant: ''
  limbs: [left_foot]
  position: [0.891764281119443, 0.1, 1.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 6
- name: step6/right
  kind: step
  variant: ''
  limbs: [right_foot]
  position: [0.891764281119443, -0.1, 1.2]
  rotation:
  - [1.0, 0.0, 0.0]
  - [0.0, 1.0, 0.0]
  - [0.0, 0.0, 1.0]
  half_extents: [0.035, 0.1]
  limits: foot_1
  body: 6
- name: step6/left_hand
  kind: step
  variant: ''
  limbs: [left_hand]
  position: [0.8867642811194429, 0.2, 1.2]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 6
- name: step6/right_hand
  kind: step
  variant: ''
  limbs: [right_hand]
  position: [0.8867642811194429, -0.2, 1.2]
  rotation:
  - [-0.0, 1.0, 0.0]
  - [-1.0, 0.0, 0.0]
  - [-0.0, 0.0, 1.0]
  half_extents: [0.05, 0.03]
  limits: hand
  body: 6
- name: rail_left/0
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.5285957295774527, 0.33, 0.35684040286651336]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/1
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.5649927530040729, 0.33, 0.45684040286651334]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/2
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.6013897764306931, 0.33, 0.5568404028665133]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/3
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.6377867998573133, 0.33, 0.6568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/4
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.6741838232839337, 0.33, 0.7568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/5
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.7105808467105539, 0.33, 0.8568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/6
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.7469778701371741, 0.33, 0.9568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/7
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.7833748935637943, 0.33, 1.0568404028665133]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/8
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.8197719169904146, 0.33, 1.1568404028665134]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/9
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.8561689404170348, 0.33, 1.2568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/10
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.892565963843655, 0.33, 1.356840402866513]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/11
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.9289629872702754, 0.33, 1.4568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/12
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [0.9653600106968956, 0.33, 1.5568404028665133]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/13
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.001757034123516, 0.33, 1.6568404028665134]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/14
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.0381540575501362, 0.33, 1.756840402866513]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/15
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.0745510809767564, 0.33, 1.856840402866513]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/16
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.1109481044033767, 0.33, 1.9568404028665132]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/17
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.1473451278299969, 0.33, 2.0568404028665133]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_left/18
  kind: rail
  variant: ''
  limbs: [left_hand]
  position: [1.183742151256617, 0.33, 2.156840402866513]
  rotation:
  - [0.3420201433256689, 0.0, -0.9396926207859084]
  - [0.0, 1.0, 0.0]
  - [0.9396926207859083, -0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 7
- name: rail_right/0
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.5285957295774527, -0.33, 0.35684040286651336]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/1
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.5649927530040729, -0.33, 0.45684040286651334]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/2
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.6013897764306931, -0.33, 0.5568404028665133]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/3
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.6377867998573133, -0.33, 0.6568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/4
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.6741838232839337, -0.33, 0.7568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/5
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.7105808467105539, -0.33, 0.8568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/6
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.7469778701371741, -0.33, 0.9568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/7
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.7833748935637943, -0.33, 1.0568404028665133]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/8
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.8197719169904146, -0.33, 1.1568404028665134]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/9
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.8561689404170348, -0.33, 1.2568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/10
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.892565963843655, -0.33, 1.356840402866513]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/11
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.9289629872702754, -0.33, 1.4568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/12
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [0.9653600106968956, -0.33, 1.5568404028665133]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/13
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.001757034123516, -0.33, 1.6568404028665134]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/14
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.0381540575501362, -0.33, 1.756840402866513]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/15
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.0745510809767564, -0.33, 1.856840402866513]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/16
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.1109481044033767, -0.33, 1.9568404028665132]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/17
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.1473451278299969, -0.33, 2.0568404028665133]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
- name: rail_right/18
  kind: rail
  variant: ''
  limbs: [right_hand]
  position: [1.183742151256617, -0.33, 2.156840402866513]
  rotation:
  - [-0.3420201433256689, -0.0, -0.9396926207859084]
  - [0.0, -1.0, 0.0]
  - [-0.9396926207859083, 0.0, 0.3420201433256689]
  half_extents: [0.05, 0.02]
  limits: hand
  body: 8
