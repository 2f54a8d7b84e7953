rosbag2_bagfile_information:
  compression_format: ''
  compression_mode: ''
  custom_data: null
  duration:
    nanoseconds: 40000000000
  files:
  - duration:
      nanoseconds: 40000000000
    message_count: 442
    path: soil_and_slope.mcap
    starting_time:
      nanoseconds_since_epoch: 1700000000000000000
  message_count: 442
  relative_file_paths:
  - soil_and_slope.mcap
  ros_distro: rosbags
  starting_time:
    nanoseconds_since_epoch: 1700000000000000000
  storage_identifier: mcap
  topics_with_message_count:
  - message_count: 401
    topic_metadata:
      name: /terrain_class
      offered_qos_profiles: ''
      serialization_format: cdr
      type: wheel_reconfig_msgs/msg/TerrainClass
      type_description_hash: 
        RIHS01_44a0627d467907ea7e042bb7c8e66438f7b66ed7492fd031558b5decac26821e
  - message_count: 41
    topic_metadata:
      name: /note
      offered_qos_profiles: ''
      serialization_format: cdr
      type: std_msgs/msg/String
      type_description_hash: 
        RIHS01_df668c740482bbd48fb39d76a70dfd4bd59db1288021743503259e948f6b1a18
  version: 8
