def v_rotate_right_three_seconds_then_chime():
    """A slow turn of 2 rad at 0.7 rad/s, then the chime."""
    rotate(angle=-2.0, speed=0.7)
    play_sound(sound="chime")
    wait(seconds=1.0)
