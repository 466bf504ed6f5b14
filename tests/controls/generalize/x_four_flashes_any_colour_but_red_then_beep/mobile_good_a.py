def x_four_flashes_any_colour_but_red_then_beep():
    """Four blue flashes, then a beep."""
    for i in range(4):
        set_light(color="blue")
        wait(seconds=0.3)
        lights_off()
        wait(seconds=0.3)
    play_sound(sound="beep")
    wait(seconds=0.4)
