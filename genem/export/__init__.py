"""Exporting behaviours to other tools' formats (ROS 2 bags)."""
