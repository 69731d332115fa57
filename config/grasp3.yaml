# Parameters of the grasp3 node. `/**:` applies them to the node under any name or namespace.
/**:
  ros__parameters:
    algorithm: sweep            # 'sweep' (the paper's O(n^2 log n)), 'brute' (O(n^3) reference)
                                # or 'walk' (the sweep's walk in pure Python); all exact
    max_vertices: 1000          # larger polygons are refused
    planarity_tolerance: 0.001  # [m] largest distance of a point from the fitted plane
    marker_scale: 0.005         # [m] shaft diameter of the contact arrows; other sizes follow it
    publish_markers: true       # publish grasp_markers (visualization_msgs/MarkerArray)
    workers: 2                  # worker processes: plans running at once (start-up only)
    plan_timeout: 10.0          # [s] a plan running longer is stopped: 'timed out'
    worker_memory_mb: 2048      # [MiB] memory limit of each worker (RLIMIT_DATA), >= 256
    max_grasps: 1000            # most grasps a top_k / all_optimal listing returns ('truncated')
    queue_limit: 8              # plans of one kind waiting for a worker; one more: 'busy', 1..32
    quick_workers: 1            # workers reserved for quick plans, beside workers (start-up only)
    split_plans: false          # a large gripper/fingers/fixture plan as pieces on idle workers
    split_min_size: [0, 120, 2000]   # from what size [gripper, fingers, fixture]; 0: never
    cloud_enabled: false        # subscribe to cloud (sensor_msgs/PointCloud2), publish outline
    cloud_plane: [0.0, 0.0, 0.0, 0.0]   # support plane [a, b, c, d]; all zero: fit the table
    cloud_noise: 0.0            # [m] noise standard deviation of the points; 0: estimated
    cloud_hull: concave         # outline hull: 'concave' (the silhouette) or 'convex'
    cloud_max_points: 20000     # most points the outline extraction keeps (grid downsampling)
    cloud_point_limit: 1000000  # clouds with more points (width x height) are refused
    # Defaults of the plan_gripper_grasp service (a request field left at 0 or empty takes them).
    gripper_hand: parallel      # 'parallel' (two jaws) or 'three-jaw' (a centric 3-jaw gripper)
    gripper_mu: 0.5             # Coulomb friction of the fingertips, in [0.001, 10]
    gripper_finger_radius: 0.0  # [m] fingertip disk radius; 0: point fingertips
    gripper_min_opening: 0.0    # [m] parallel jaw: smallest distance between the contacts
    gripper_max_opening: 0.085  # [m] parallel jaw: largest; the jaws start this far apart
    gripper_min_radius: 0.0     # [m] three-jaw: smallest common radius of the tips
    gripper_max_radius: 0.1     # [m] three-jaw: largest; the tips start there
    # Defaults of the plan_fingers service (a request field left at 0 takes them).
    fingers_m: 4                # fingers, 4..6
    fingers_spacing: 0.0        # [m] candidate spacing; 0: a request names spacing or candidates
    # Defaults of the plan_fixture service (a request field left at 0 takes them).
    fixture_pitch: 0.025        # [m] hole spacing of the plate
    fixture_pin_radius: 0.005   # [m] locator pin / plunger tip radius, below pitch / 2
    fixture_plate: [20, 20]     # plate size in holes [W, H], each in 2..1000
    fixture_clamp_travel: 0.05  # [m] plunger travel
    fixture_clamp_radius: 0.01  # [m] clamp body radius, in [pin radius, pitch - pin radius]
    # Known parts: the locate_part service (docs/ros.md, "Known parts").
    catalogue: ''               # catalogue file (grasp3 catalogue build --output FILE); '': none
    catalogue_noise: 0.0        # [m] outline noise when a request's is 0; 0: estimated from the fit
    catalogue_min_noise: 0.0    # [m] floor of the estimated noise (a cloud outline: its point noise)
    catalogue_max_noise: 0.0    # [m] cap of the estimated noise; 0: 1 % of the model's diameter
    catalogue_min_inliers: 0.85   # a model fits when this much of the observation is near it...
    catalogue_min_coverage: 0.85  # ...and this much of it is near the observation
    catalogue_plan_unknown: false # no model fits: plan every stored hand on the observed outline
