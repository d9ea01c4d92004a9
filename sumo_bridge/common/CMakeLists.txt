# fraccol::common — what every room shares: files written atomically, child processes,
# the exit codes.
fraccol_add_room(common
  SOURCES
    src/atomic_file.cc
    src/child_process.cc
    src/file_text.cc
    src/run_directory.cc
    src/temp_files.cc
  PRIVATE fraccol::risk)
