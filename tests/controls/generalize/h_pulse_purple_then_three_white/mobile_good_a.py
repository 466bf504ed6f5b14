def h_pulse_purple_then_three_white():
    """A three-second purple pulse, then three short white flashes with dark gaps between them."""
    set_light(color="purple", pattern="pulse", duration=3.0)
    wait(seconds=3.2)
    for i in range(3):
        set_light(color="white", duration=0.3)
        wait(seconds=0.6)
