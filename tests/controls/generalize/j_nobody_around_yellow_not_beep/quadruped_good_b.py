def j_nobody_around_yellow_not_beep():
    """Three dimmer yellow flashes, a little apart."""
    for i in range(3):
        set_leds(color="yellow", brightness=0.6)
        wait(seconds=0.4)
        leds_off()
        wait(seconds=0.4)
