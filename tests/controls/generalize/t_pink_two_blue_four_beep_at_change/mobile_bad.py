def t_pink_two_blue_four_beep_at_change():
    """Beeps at the start instead of at the change."""
    play_sound(sound="beep")
    set_light(color="pink")
    wait(seconds=2.0)
    set_light(color="blue")
    wait(seconds=4.0)
    lights_off()
