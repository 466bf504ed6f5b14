def sigh():
    """Sigh: a slow, silent breath in and out (the body rises, then sinks), for weariness or mild disappointment."""
    set_body_pose(height=0.06, speed_scale=0.4)
    set_body_pose(height=-0.1, pitch=0.1, speed_scale=0.25)
    wait(seconds=0.6)
    stand(speed_scale=0.3)
