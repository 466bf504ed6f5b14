def startle():
    """Startle: jump at a sudden surprise or fright, surprised or scared (antennas shoot out, the head jerks back)."""
    set_antennas(left=0.9, right=0.9, duration=0.1)
    set_head_pose(pitch=-0.35, z=0.025, duration=0.15)
    wait(seconds=0.6)
    set_head_pose(pitch=0.0, z=0.0, duration=0.8)
    set_antennas(left=0.0, right=0.0, duration=0.6)
