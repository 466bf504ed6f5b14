def v_rotate_right_three_seconds_then_chime():
    """Three radians at 1 rad/s to the right (about 3 s), then the chime."""
    rotate(angle=-3.0, speed=1.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
