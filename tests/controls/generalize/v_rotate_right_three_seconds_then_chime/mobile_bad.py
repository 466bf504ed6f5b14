def v_rotate_right_three_seconds_then_chime():
    """Makes a quarter turn at full speed instead (far under three seconds)."""
    rotate(angle=-math.pi / 2, speed=1.5)
    play_sound(sound="chime")
    wait(seconds=0.8)
