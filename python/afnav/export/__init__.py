"""Runs out to the robotics ecosystem: MCAP files with ROS 2 message encodings for Foxglove
(``afnav export RUN_DIR --mcap FILE``, ``afnav run ... --mcap``). See docs/ecosystem.md.

``run_dir``: what a run folder holds and how it is read back (series, summary, scenario,
energyscapes); ``ros_types``: the ROS 2 message types (rosbags' type store, plus the eRTIS
community's ``rtis_msgs/msg/Energyscape``); ``mcap_writer``: a run as MCAP topics.
"""
