def c_turn_around_then_nod_3():
    """Rotate the other way round, then three nods, standing up straight after each."""
    rotate(angle=-math.pi, speed=0.6)
    for i in range(3):
        set_body_pose(pitch=0.25, speed_scale=0.9)
        stand(speed_scale=0.9)
