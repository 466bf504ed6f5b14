def r_alternate_yellow_flash_beep():
    """Three rounds of a 0.4 s yellow flash and then a beep."""
    for i in range(3):
        set_light(color="yellow", duration=0.4)
        wait(seconds=0.6)
        play_sound(sound="beep")
        wait(seconds=0.5)
