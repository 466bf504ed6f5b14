def f_half_turn_right_chime_green():
    """Half turn to the left (wrong: it was to the right)."""
    rotate(angle=math.pi)
    play_sound(sound="chime")
    wait(seconds=0.8)
    set_light(color="green")
