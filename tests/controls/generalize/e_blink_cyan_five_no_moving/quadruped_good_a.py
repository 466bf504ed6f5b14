def e_blink_cyan_five_no_moving(times: int = 5, on_s: float = 0.4, off_s: float = 0.4):
    """Five cyan blinks by hand, standing still."""
    for i in range(times):
        set_leds(color="cyan")
        wait(seconds=on_s)
        leds_off()
        wait(seconds=off_s)
