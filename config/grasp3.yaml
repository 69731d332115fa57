# Parameters of the grasp3 node. `/**:` applies them to the node under any name or namespace.
/**:
  ros__parameters:
    algorithm: sweep            # 'sweep' (the paper's O(n^2 log n)) or 'brute' (O(n^3) reference)
    max_vertices: 1000          # larger polygons are refused
    planarity_tolerance: 0.001  # [m] largest distance of a point from the fitted plane
    marker_scale: 0.005         # [m] shaft diameter of the contact arrows; other sizes follow it
    publish_markers: true       # publish grasp_markers (visualization_msgs/MarkerArray)
    workers: 2                  # worker processes: plans running at once (start-up only)
    plan_timeout: 10.0          # [s] a plan running longer is stopped: 'timed out'
    worker_memory_mb: 2048      # [MiB] memory limit of each worker (RLIMIT_DATA), >= 256
    max_grasps: 1000            # most grasps a top_k / all_optimal listing returns ('truncated')
    cloud_enabled: false        # subscribe to cloud (sensor_msgs/PointCloud2), publish outline
    cloud_plane: [0.0, 0.0, 0.0, 0.0]   # support plane [a, b, c, d]; all zero: fit the table
    cloud_noise: 0.0            # [m] noise standard deviation of the points; 0: estimated
    cloud_hull: concave         # outline hull: 'concave' (the silhouette) or 'convex'
    cloud_max_points: 20000     # most points the outline extraction keeps (grid downsampling)
    cloud_point_limit: 1000000  # clouds with more points (width x height) are refused
