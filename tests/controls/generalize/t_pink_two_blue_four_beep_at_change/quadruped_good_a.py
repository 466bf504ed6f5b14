def t_pink_two_blue_four_beep_at_change():
    """Pink 2 s, then blue with a beep at the switch, 4 s, then off."""
    set_leds(color="pink")
    wait(seconds=2.0)
    set_leds(color="blue")
    play_sound(sound="beep")
    wait(seconds=4.0)
    leds_off()
