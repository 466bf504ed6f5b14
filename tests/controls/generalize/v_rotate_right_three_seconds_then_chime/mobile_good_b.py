def v_rotate_right_three_seconds_then_chime():
    """A slow turn, 0.5 rad/s for 1.5 rad, then the chime."""
    rotate(angle=-1.5, speed=0.5)
    wait(seconds=0.3)
    play_sound(sound="chime")
    wait(seconds=0.8)
