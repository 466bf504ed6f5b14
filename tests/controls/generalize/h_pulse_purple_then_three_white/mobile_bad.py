def h_pulse_purple_then_three_white():
    """The purple pulse, then only two white flashes (wrong: three were asked for)."""
    set_light(color="purple", pattern="pulse", duration=3.0)
    wait(seconds=3.2)
    for i in range(2):
        set_light(color="white", duration=0.3)
        wait(seconds=0.6)
