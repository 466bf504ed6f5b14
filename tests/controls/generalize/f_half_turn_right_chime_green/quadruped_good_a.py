def f_half_turn_right_chime_green():
    """Half turn clockwise, chime, then green once the chime is over."""
    rotate(angle=-math.pi)
    play_sound(sound="chime")
    wait(seconds=0.8)
    set_leds(color="green")
