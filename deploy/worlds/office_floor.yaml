# An office floor from a ROS map_server occupancy map (maps/office_floor.png, 0.05 m/px,
# made by make_assets.py): a 24 m corridor between six offices behind 1 m doors, walls extruded
# to 2.8 m, a diagonal screen in the north-east office (1 px wide: its diagonal pixels are
# joined), a few specks of map noise, and furniture as objects. Every passage is >= 0.9 m wide.
format: ariadne-world/1
name: office_floor
description: Corridor with six furnished offices, walls from an occupancy map
robot:
  start: [2.0, 7.25, 0]
default_reflectance: 0.55
ceiling: 2.8
objects:
  - occupancy_map:
      name: building
      image: maps/office_floor.png
      resolution: 0.05
      origin: [-0.5, -0.5, 0]
      occupied_thresh: 0.65
      free_thresh: 0.196
      negate: false
      unknown: occupied
      height: 2.8
      reflectance: 0.6
  # Offices south of the corridor (y 0..6), doors at x = 3.5, 11.5, 19.5.
  - table: {name: desk_s1, center: [2.0, 1.2], size: [1.6, 0.8], height: 0.75, top_thickness: 0.03,
            leg_radius: 0.03, leg_inset: 0.05, yaw: 0, reflectance: 0.4}
  - box: {name: chair_s1, center: [2.0, 2.0, 0.45], size: [0.5, 0.5, 0.9], yaw: 10}
  - box: {name: cabinet_s1, center: [7.5, 1.0, 0.65], size: [0.5, 1.6, 1.3]}
  - table: {name: desk_s2, center: [12.0, 0.9], size: [1.8, 0.9], height: 0.75, top_thickness: 0.03,
            leg_radius: 0.03, leg_inset: 0.05, yaw: 0, reflectance: 0.4}
  - box: {name: chair_s2, center: [12.0, 1.9, 0.45], size: [0.5, 0.5, 0.9], yaw: -15}
  - table: {name: meeting_table, center: [20.0, 3.0], size: [2.4, 1.2], height: 0.75, top_thickness: 0.04,
            leg_radius: 0.04, leg_inset: 0.15, yaw: 0, reflectance: 0.35}
  - box: {name: shelf_s3, center: [23.6, 3.0, 1.0], size: [0.4, 2.0, 2.0]}
  # Offices north of the corridor (y 8.5..14).
  - table: {name: desk_n1, center: [2.0, 12.9], size: [1.6, 0.8], height: 0.75, top_thickness: 0.03,
            leg_radius: 0.03, leg_inset: 0.05, yaw: 0, reflectance: 0.4}
  - box: {name: chair_n1, center: [2.0, 12.1, 0.45], size: [0.5, 0.5, 0.9], yaw: 5}
  - table: {name: standing_desk_n2, center: [12.0, 13.2], size: [1.4, 0.7], height: 1.10, top_thickness: 0.03,
            leg_radius: 0.025, leg_inset: 0.15, yaw: 0, reflectance: 0.4}
  - box: {name: cabinet_n2, center: [8.5, 13.0, 0.65], size: [0.5, 1.6, 1.3]}
  - cylinder: {name: plant_n3, center: [23.2, 13.2], radius: 0.3, bottom: 0, top: 1.2, reflectance: 0.2}
  # Corridor: a bin at the east end.
  - cylinder: {name: bin_corridor, center: [23.4, 7.25], radius: 0.2, bottom: 0, top: 0.7}
