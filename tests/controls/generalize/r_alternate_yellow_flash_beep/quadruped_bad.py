def r_alternate_yellow_flash_beep():
    """Starts with the beep instead of the flash (wrong order)."""
    for i in range(3):
        play_sound(sound="beep")
        wait(seconds=0.5)
        set_leds(color="yellow", duration=0.4)
        wait(seconds=0.6)
