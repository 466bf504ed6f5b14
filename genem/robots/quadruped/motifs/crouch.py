def crouch(depth: float = 0.2, seconds: float = 1.5):
    """Crouch: lower the body close to the ground, tense and ready (to hide, sneak or pounce), then stand again.

    depth: 0.05..0.3 m
    seconds: 0.0..10.0 s
    """
    set_body_pose(height=-depth, pitch=0.1, speed_scale=0.8)
    wait(seconds=seconds)
    stand(speed_scale=0.6)
