def laugh(times: int = 3):
    """Laugh: find something funny and chuckle, the head bobbing quickly up and down (amused, a good joke).

    times: 1..6
    """
    play_sound(sound="happy")
    for i in range(times):
        tilt_head(angle=-0.15, speed=3.0)
        tilt_head(angle=0.0, speed=3.0)
