# Simulated 3D laser scanner (laser_sim::LaserSimConfig, loaded by LoadLaserSimConfigFile).
# Every key is optional; these values are the defaults and reproduce the paper's scanner: a SICK
# LMS-type 2D scanner (180 deg fan) nodded by a servo through 120 deg, 181 x 256 rays in 3.4 s.
# Units are in the key names. The model is described in docs/algorithms.md
# ("World and scanner simulation").
geometry:
  points_per_slice: 181      # rays per 2D slice: 181 (1 deg), 361 (0.5 deg) or 721 (0.25 deg)
  slices: 256                # slices per scan: 128 or 256
  fan_deg: 180.0             # opening angle of the 2D fan
  pitch_min_deg: -60.0       # first slice (looking down)
  pitch_max_deg: 60.0        # last slice (looking up)
  mount_x_m: 0.15            # pitch axis ahead of the robot centre (robot frame, x forward)
  mount_y_m: 0.0             # pitch axis left of the robot centre
  mount_z_m: 0.80            # pitch axis above the floor
  optical_offset_z_m: 0.05   # optical centre above the pitch axis (rides on the nodding head)
  min_range_m: 0.10          # shorter returns are invalid
  max_range_m: 32.0          # longer returns and misses are invalid
range_noise_sigma_m: 0.01    # Gaussian range noise (SICK LMS: about 1 cm)
reflectance_noise_sigma: 0.02    # Gaussian noise on the 0..1 reflectance
reflectance_half_range_m: 15.0   # distance at which the distance fall-off halves the reflectance
slice_time_1deg_s: 0.013     # one slice at 1 deg resolution; 0.5 deg takes 2x, 0.25 deg 4x
scan_overhead_s: 0.072       # per scan (servo back, sync): 256 x 13 ms + 72 ms = 3.4 s
seed: 1                      # noise seed: same seed + sequence + pose = same scan, bit for bit
threads: 1                   # ray-casting threads: 1 = single core, 0 = all hardware threads
