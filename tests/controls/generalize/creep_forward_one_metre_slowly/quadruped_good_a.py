def creep_forward_one_metre_slowly(distance: float = 1.0, speed: float = 0.15):
    """Walk one metre ahead at a crawl, body a little low like a stalking cat."""
    set_body_pose(height=-0.08, speed_scale=0.4)
    walk(distance=distance, speed=speed)
