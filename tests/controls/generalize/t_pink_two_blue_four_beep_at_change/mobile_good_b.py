def t_pink_two_blue_four_beep_at_change():
    """Timed lights: pink for 2 s, the beep, then blue for 4 s."""
    set_light(color="pink", duration=2.0)
    wait(seconds=2.0)
    play_sound(sound="beep")
    set_light(color="blue", duration=4.0)
    wait(seconds=4.0)
