def x_four_flashes_any_colour_but_red_then_beep():
    """Four flashes in four different colours (none red), then a beep."""
    for c in ["green", "yellow", "purple", "white"]:
        set_light(color=c, duration=0.4)
        wait(seconds=0.7)
    play_sound(sound="beep")
    wait(seconds=0.4)
