def t_pink_two_blue_four_beep_at_change():
    """Swaps the durations: pink 4 s and blue 2 s."""
    set_leds(color="pink")
    wait(seconds=4.0)
    set_leds(color="blue")
    play_sound(sound="beep")
    wait(seconds=2.0)
    leds_off()
