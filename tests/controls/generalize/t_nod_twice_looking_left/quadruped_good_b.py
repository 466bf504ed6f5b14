def t_nod_twice_looking_left():
    """Turn the base left, nod twice, turn back."""
    rotate(angle=0.7)
    for i in range(2):
        set_body_pose(pitch=0.3, speed_scale=0.9)
        stand(speed_scale=0.9)
    rotate(angle=-0.7)
