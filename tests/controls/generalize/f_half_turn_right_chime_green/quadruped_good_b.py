def f_half_turn_right_chime_green():
    """Two quarter turns right, then the chime and the green light together."""
    rotate(angle=-math.pi / 2, speed=0.8)
    rotate(angle=-math.pi / 2, speed=0.8)
    play_sound(sound="chime")
    set_leds(color="green", brightness=0.6)
    wait(seconds=1.0)
