def h_pulse_purple_then_three_white():
    """A dimmer purple pulse, then three white flashes switched on and off by hand."""
    set_leds(color="purple", pattern="pulse", brightness=0.6, duration=2.9)
    wait(seconds=3.2)
    for i in range(3):
        set_leds(color="white", brightness=0.9)
        wait(seconds=0.25)
        leds_off()
        wait(seconds=0.35)
