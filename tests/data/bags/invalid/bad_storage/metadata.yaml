rosbag2_bagfile_information:
  version: 5
  storage_identifier: rosbag_v2
  relative_file_paths:
    - run.bag
