def laugh(times: int = 3):
    """Laugh: find something funny and chuckle, the body bobbing quickly up and down (amused, a good joke).

    times: 1..6
    """
    play_sound(sound="happy")
    for i in range(times):
        set_body_pose(pitch=0.12, speed_scale=1.0)
        set_body_pose(pitch=0.0, speed_scale=1.0)
