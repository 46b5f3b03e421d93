# A small furnished room (6 x 5 m, 2.6 m high) with a door into a closet: few objects, for
# fast tests. Every passage is >= 0.9 m wide.
format: ariadne-world/1
name: small_room
description: Small room with a desk, a standing table, a cabinet and a closet behind a door
robot:
  start: [1.2, 1.5, 0]
default_reflectance: 0.5
ceiling: 2.6
objects:
  # Segment 1 is the east wall (x = 6), with the closet door at y 0.6..1.6.
  - walls:
      name: room_walls
      points: [[0, 0], [6, 0], [6, 5], [0, 5]]
      closed: true
      height: 2.6
      thickness: 0.2
      openings: [{segment: 1, offset: 0.6, width: 1.0, bottom: 0.0, top: 2.1}]
  - walls:
      name: closet_walls
      points: [[6, 0], [7.8, 0], [7.8, 2.4], [6, 2.4]]
      height: 2.6
      thickness: 0.2
  - table: {name: desk, center: [1.2, 4.3], size: [1.4, 0.7], height: 0.75, top_thickness: 0.03,
            leg_radius: 0.03, leg_inset: 0.06, yaw: 0, reflectance: 0.4}
  - box: {name: chair, center: [1.2, 3.6, 0.45], size: [0.45, 0.45, 0.9]}
  - box: {name: cabinet, center: [5.5, 4.55, 0.9], size: [0.8, 0.5, 1.8], reflectance: 0.3}
  - cylinder: {name: bin, center: [3.0, 4.65], radius: 0.15, bottom: 0, top: 0.4}
  - table: {name: standing_table, center: [4.0, 1.5], size: [0.7, 0.7], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.12, yaw: 15, reflectance: 0.35}
