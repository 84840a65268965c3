rosbag2_bagfile_information:
  version: 5
  storage_identifier: mcap
  compression_format: zstd
  compression_mode: file
  relative_file_paths:
    - run.mcap.zstd
