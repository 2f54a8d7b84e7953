# Parameters of `wheel-reconfig node` (ROS 2 parameter file): every parameter at its
# built-in default (the node runs without this file; a test keeps the two equal).
# Use:  wheel-reconfig node --params-file config/node.yaml
#   or: wheel-reconfig node --ros-args --params-file config/node.yaml -p dwell_time_s:=2.0
#       -r __ns:=/rover -r __node:=wheel_reconfig -r terrain_class:=/perception/terrain
# The top-level key names the node as ROS does: `wheel_reconfig` (= /wheel_reconfig, root
# namespace), /rover/wheel_reconfig, /**/wheel_reconfig or /** (every node); nested namespace
# keys work too. Sections for other nodes and undeclared names are ignored with a warning;
# a bad value for a declared name stops the node with an error naming it. ROS_DOMAIN_ID is
# read from the environment (0-232). Topics (terrain_class, wheel_state, wheel_reconfig,
# pwm_setpoint) are relative to the node namespace; /diagnostics is absolute. Rename with -r.
# `ros2 param describe` shows each parameter's type, range and whether it is read-only.
/**/wheel_reconfig:                # this node in any namespace (launch files set one)
  ros__parameters:
    table_file: ""                 # look-up table (made by `wheel-reconfig table build`); "" = built-in
    table_fingerprint: ""          # expected table fingerprint; "" = not checked
    wheel_names: [front_left, middle_left, rear_left, front_right, middle_right, rear_right]
    frame_id: base_link            # frame_id of published headers

    # Decision (terrain_class -> wheel_reconfig)
    confidence_threshold: 0.6      # labels below this confidence (0-1) are ignored
    dwell_time_s: 1.0              # a changed decision must hold this long before it is sent (debounce)
    hysteresis: 0.1                # look-up hold, fraction of a grid spacing (0-0.5)
    on_demand: true                # on a table miss, simulate every candidate with the table's model (plant or steady)
    simulation_budget_s: 0.5       # time budget of one on-demand decision; overrun -> FALLBACK
    cache_size: 64                 # on-demand results kept (oldest evicted)

    # Safety
    terrain_timeout_s: 2.0         # terrain_class older than this is stale
    wheel_state_timeout_s: 0.5     # wheel_state older than this is stale
    stale_action: stop             # stop (zero PWM) or hold (keep geometry and feed-forward)

    # Actuator
    radius_tolerance_m: 0.002      # a wheel within this of the target radius is there
    retry_s: 5.0                   # re-send the command to an IDLE actuator still off target after this

    # Drive (pwm_setpoint)
    pwm_rate_hz: 20.0              # pwm_setpoint rate (1-1000 Hz)
    target_speed_m_s: 0.1          # commanded ground speed
    wheel_load_n: 71.0             # static vertical load per wheel (57.42 kg x 3.711 m/s^2 / 3), for the expected torque (4.12-4.14)
    motor:                         # DC drive motor at the wheel shaft (thesis 4.3, Table 4.1)
      voltage_v: 24.0
      stall_torque_nm: 30.0
      no_load_speed_rpm: 50.0
      stall_current_a: 10.0
      no_load_current_a: 0.0
      law: thesis                  # thesis (4.25-4.27) or armature
    pi:                            # PI trim on measured wheel speed, added to the feed-forward duty
      enabled: true
      kp: 5.0                      # % duty per rad/s of speed error
      ki: 10.0                     # % duty per rad/s per s
      trim_limit_pct: 20.0         # |trim| limit (anti-windup clamps the integral here)

    # Middleware
    diagnostics_period_s: 1.0      # /diagnostics period
    qos:
      terrain_class: reliable      # reliable (ROS default, keep-last depth) or sensor_data (best effort, depth 5)
      wheel_state: reliable
      pwm_setpoint: reliable
      depth: 10                    # keep-last depth of reliable topics
    use_sim_time: false            # follow /clock (rosgraph_msgs/msg/Clock) instead of the wall clock
