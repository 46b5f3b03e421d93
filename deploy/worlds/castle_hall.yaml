# The main hall of castle Birlinghoven (Nuechter, Surmann, Hertzberg, ICAR 2003), as a model:
# a 30 x 20 m hall, 6.5 m high, with two rows of pillars, standing tables whose tops jut out
# beyond their legs, a banquet table with benches, chairs, a fireplace, a piano, windows, and
# three side rooms to the north (library, vestibule, salon) behind doors. Not a survey of the
# real building. Every passage the robot needs is at least 0.9 m wide.
format: ariadne-world/1
name: castle_hall
description: Main hall of castle Birlinghoven (model) with pillars, standing tables and three side rooms
robot:
  start: [2.5, 10.0, 0]
default_reflectance: 0.5
floor: true
ceiling: 6.5
objects:
  # Outer walls: segment 0 south (y = 0), 1 east (x = 30), 2 north (y = 27), 3 west (x = 0).
  - walls:
      name: outer_walls
      points: [[0, 0], [30, 0], [30, 27], [0, 27]]
      closed: true
      height: 6.5
      thickness: 0.6
      reflectance: 0.45
      openings:
        - {segment: 0, offset: 4.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 0, offset: 10.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 0, offset: 16.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 0, offset: 22.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 1, offset: 4.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 1, offset: 13.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 3, offset: 9.2, width: 1.6, bottom: 1.2, top: 4.8}
        - {segment: 3, offset: 15.2, width: 1.6, bottom: 1.2, top: 4.8}
  # The hall's north wall with a door to the library, a double door to the vestibule and a door
  # to the salon.
  - walls:
      name: hall_north_wall
      points: [[0, 20], [30, 20]]
      height: 6.5
      thickness: 0.4
      reflectance: 0.45
      openings:
        - {segment: 0, offset: 4.0, width: 1.4, bottom: 0.0, top: 2.6}
        - {segment: 0, offset: 14.0, width: 2.0, bottom: 0.0, top: 3.2}
        - {segment: 0, offset: 24.0, width: 1.4, bottom: 0.0, top: 2.6}
  - walls:
      name: library_vestibule_wall
      points: [[10, 20], [10, 27]]
      height: 6.5
      thickness: 0.3
      openings: [{segment: 0, offset: 3.0, width: 1.0, bottom: 0.0, top: 2.2}]
  - walls:
      name: vestibule_salon_wall
      points: [[20, 20], [20, 27]]
      height: 6.5
      thickness: 0.3
      openings: [{segment: 0, offset: 3.0, width: 1.0, bottom: 0.0, top: 2.2}]
  # Two rows of stone pillars.
  - cylinder: {name: pillar_s1, center: [6, 6.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_s2, center: [12, 6.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_s3, center: [18, 6.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_s4, center: [24, 6.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_n1, center: [6, 13.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_n2, center: [12, 13.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_n3, center: [18, 13.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  - cylinder: {name: pillar_n4, center: [24, 13.5], radius: 0.35, bottom: 0, top: 6.5, reflectance: 0.6}
  # Standing tables (1.10 m): their tops jut out 0.1 to 0.25 m beyond the legs.
  - table: {name: standing_table_1, center: [3.5, 4.0], size: [1.6, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.25, yaw: 0, reflectance: 0.35}
  - table: {name: standing_table_2, center: [9.0, 10.0], size: [0.8, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.15, yaw: 0, reflectance: 0.35}
  - table: {name: standing_table_3, center: [15.0, 6.5], size: [0.8, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.15, yaw: 20, reflectance: 0.35}
  - table: {name: standing_table_4, center: [15.0, 13.5], size: [0.8, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.15, yaw: 0, reflectance: 0.35}
  - table: {name: standing_table_5, center: [21.0, 10.0], size: [1.6, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.25, yaw: 90, reflectance: 0.35}
  - table: {name: standing_table_6, center: [27.0, 16.0], size: [0.8, 0.8], height: 1.10, top_thickness: 0.04,
            leg_radius: 0.025, leg_inset: 0.15, yaw: 45, reflectance: 0.35}
  # Banquet table with two benches.
  - table: {name: banquet_table, center: [15.0, 17.0], size: [5.0, 1.0], height: 0.76, top_thickness: 0.05,
            leg_radius: 0.04, leg_inset: 0.15, yaw: 0, reflectance: 0.3}
  - box: {name: bench_south, center: [15.0, 16.1, 0.225], size: [4.6, 0.35, 0.45], reflectance: 0.3}
  - box: {name: bench_north, center: [15.0, 17.9, 0.225], size: [4.6, 0.35, 0.45], reflectance: 0.3}
  # Chairs along the west wall: seat and backrest.
  - box: {name: chair_1, center: [1.0, 12.0, 0.225], size: [0.45, 0.45, 0.45]}
  - box: {name: chair_1_back, center: [0.8, 12.0, 0.675], size: [0.05, 0.45, 0.45]}
  - box: {name: chair_2, center: [1.0, 13.0, 0.225], size: [0.45, 0.45, 0.45]}
  - box: {name: chair_2_back, center: [0.8, 13.0, 0.675], size: [0.05, 0.45, 0.45]}
  - box: {name: chair_3, center: [1.0, 14.0, 0.225], size: [0.45, 0.45, 0.45]}
  - box: {name: chair_3_back, center: [0.8, 14.0, 0.675], size: [0.05, 0.45, 0.45]}
  # Fireplace in the east wall, a grand piano in the south-east corner, a display case.
  - box: {name: fireplace, center: [29.35, 10.0, 0.7], size: [0.7, 2.4, 1.4], reflectance: 0.25}
  - prism: {name: piano, polygon: [[24.0, 1.5], [26.2, 1.5], [26.2, 2.2], [25.4, 3.1], [24.0, 3.1]],
            bottom: 0.0, top: 1.0, reflectance: 0.15}
  - box: {name: display_case, center: [6.0, 17.5, 0.5], size: [2.0, 0.6, 1.0], reflectance: 0.7}
  # Library (north-west): shelves and a reading table.
  - box: {name: shelf_west, center: [0.5, 23.5, 1.1], size: [0.4, 5.0, 2.2], reflectance: 0.3}
  - box: {name: shelf_north, center: [5.0, 26.5, 1.1], size: [6.0, 0.4, 2.2], reflectance: 0.3}
  - table: {name: reading_table, center: [5.5, 23.0], size: [1.8, 1.0], height: 0.75, top_thickness: 0.05,
            leg_radius: 0.04, leg_inset: 0.12, yaw: 0}
  # Vestibule (north, middle): coat stand and bench.
  - cylinder: {name: coat_stand, center: [11.5, 25.5], radius: 0.25, bottom: 0, top: 1.8}
  - box: {name: vestibule_bench, center: [15.0, 26.3, 0.225], size: [3.0, 0.4, 0.45]}
  # Salon (north-east): sofa, armchairs, a low table.
  - box: {name: sofa, center: [25.0, 26.2, 0.4], size: [2.2, 0.9, 0.8], reflectance: 0.4}
  - box: {name: armchair_1, center: [22.0, 24.6, 0.4], size: [0.8, 0.8, 0.8], yaw: 30, reflectance: 0.4}
  - box: {name: armchair_2, center: [28.5, 23.0, 0.4], size: [0.8, 0.8, 0.8], yaw: -20, reflectance: 0.4}
  - table: {name: salon_table, center: [25.0, 24.3], size: [1.2, 0.6], height: 0.45, top_thickness: 0.04,
            leg_radius: 0.03, leg_inset: 0.08, yaw: 0}
