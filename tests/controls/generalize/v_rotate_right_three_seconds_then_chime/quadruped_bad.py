def v_rotate_right_three_seconds_then_chime():
    """Keeps turning for about six seconds (twice as long)."""
    rotate(angle=-6.0, speed=1.0)
    play_sound(sound="chime")
    wait(seconds=0.8)
