def x_four_flashes_any_colour_but_red_then_beep():
    """Only three flashes."""
    for i in range(3):
        set_leds(color="cyan")
        wait(seconds=0.3)
        leds_off()
        wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
