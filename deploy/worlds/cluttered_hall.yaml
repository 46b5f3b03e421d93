# A 20 x 15 m hall (4 m high) crowded with about forty objects of every kind, two of them
# meshes: a bumpy sphere on a plinth (meshes/sculpture.obj, z up) and chairs modelled y-up
# (meshes/chair.obj). Objects stand on a 3.5 x 4 m grid, so the gaps between them stay
# >= 0.9 m wide.
format: ariadne-world/1
name: cluttered_hall
description: Hall crowded with boxes, pillars, tables, prisms and meshes
robot:
  start: [1.5, 1.5, 45]
default_reflectance: 0.5
ceiling: 4.0
objects:
  - walls:
      name: hall_walls
      points: [[0, 0], [20, 0], [20, 15], [0, 15]]
      closed: true
      height: 4.0
      thickness: 0.3
      openings:
        - {segment: 0, offset: 8.0, width: 2.0, bottom: 1.0, top: 3.0}
        - {segment: 2, offset: 8.0, width: 2.0, bottom: 1.0, top: 3.0}
  # Row y = 3.5
  - box: {name: crate_1, center: [3.0, 3.5, 0.4], size: [1.2, 0.8, 0.8], yaw: 15}
  - cylinder: {name: drum_1, center: [6.5, 3.5], radius: 0.35, bottom: 0, top: 0.9}
  - table: {name: table_1, center: [10.0, 3.5], size: [1.4, 0.8], height: 0.75, top_thickness: 0.04,
            leg_radius: 0.03, leg_inset: 0.08, yaw: 30}
  - prism: {name: wedge_1, polygon: [[13.0, 3.0], [14.2, 3.0], [13.2, 4.2]], bottom: 0, top: 1.2}
  - box: {name: crate_2, center: [17.0, 3.5, 0.6], size: [0.9, 0.9, 1.2], yaw: -25}
  # Row y = 7.5
  - table: {name: standing_table_1, center: [3.0, 7.5], size: [0.9, 0.9], height: 1.1, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.2, yaw: 45}
  - box: {name: crate_3, center: [6.5, 7.5, 0.3], size: [1.0, 0.6, 0.6], yaw: 70}
  - box: {name: plinth, center: [10.0, 7.5, 0.4], size: [0.8, 0.8, 0.8], reflectance: 0.7}
  - mesh: {name: sculpture, file: meshes/sculpture.obj, scale: 1.0, position: [10.0, 7.5, 1.25], yaw: 0,
           reflectance: 0.8}
  - cylinder: {name: pillar_1, center: [13.5, 7.5], radius: 0.3, bottom: 0, top: 4.0}
  - prism: {name: l_block, polygon: [[16.4, 7.0], [17.6, 7.0], [17.6, 7.4], [16.8, 7.4], [16.8, 8.2], [16.4, 8.2]],
            bottom: 0, top: 0.9}
  # Row y = 11.5
  - mesh: {name: chair_1, file: meshes/chair.obj, scale: 1.0, position: [3.0, 11.5, 0], yaw: 0, up: y}
  - mesh: {name: chair_2, file: meshes/chair.obj, scale: 1.0, position: [3.8, 11.9, 0], yaw: 200, up: y}
  - table: {name: table_2, center: [6.5, 11.5], size: [1.2, 1.2], height: 0.72, top_thickness: 0.04,
            leg_radius: 0.03, leg_inset: 0.1, yaw: 0}
  - cylinder: {name: drum_2, center: [10.0, 11.5], radius: 0.4, bottom: 0, top: 1.1}
  - box: {name: crate_4, center: [13.5, 11.5, 0.25], size: [1.1, 1.1, 0.5], yaw: 40}
  - table: {name: standing_table_2, center: [17.0, 11.5], size: [1.4, 0.7], height: 1.1, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.2, yaw: -30}
  # Along the walls
  - box: {name: shelf_w, center: [0.45, 7.5, 1.0], size: [0.3, 3.0, 2.0]}
  - box: {name: shelf_e, center: [19.55, 7.5, 1.0], size: [0.3, 3.0, 2.0]}
  - box: {name: counter_n, center: [10.0, 14.45, 0.5], size: [4.0, 0.5, 1.0]}
  - cylinder: {name: bin_1, center: [0.5, 14.5], radius: 0.2, bottom: 0, top: 0.6}
  - cylinder: {name: bin_2, center: [19.5, 0.5], radius: 0.2, bottom: 0, top: 0.6}
  - box: {name: box_small_1, center: [8.25, 0.6, 0.2], size: [0.4, 0.4, 0.4]}
  - box: {name: box_small_2, center: [11.75, 0.6, 0.2], size: [0.4, 0.4, 0.4], yaw: 30}
  - cylinder: {name: column_sw, center: [5.0, 5.5], radius: 0.2, bottom: 0, top: 4.0}
  - cylinder: {name: column_se, center: [15.0, 5.5], radius: 0.2, bottom: 0, top: 4.0}
  - cylinder: {name: column_nw, center: [5.0, 9.5], radius: 0.2, bottom: 0, top: 4.0}
  - cylinder: {name: column_ne, center: [15.0, 9.5], radius: 0.2, bottom: 0, top: 4.0}
  - box: {name: low_box, center: [8.25, 5.5, 0.1], size: [0.6, 0.6, 0.2]}
  - box: {name: hanging_sign, center: [10.0, 5.5, 2.6], size: [1.5, 0.05, 0.6]}
  - prism: {name: ramp_block, polygon: [[11.5, 9.3], [12.3, 9.3], [12.3, 9.7], [11.5, 9.9]], bottom: 0, top: 0.3}
