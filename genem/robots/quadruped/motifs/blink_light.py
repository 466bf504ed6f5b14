def blink_light(color: str = "yellow", times: int = 2, on_s: float = 0.25):
    """Blink light: flash the body lights a number of times, a quick attention signal.

    color: colour
    times: 1..10
    on_s: 0.1..2.0 s
    """
    for i in range(times):
        set_leds(color=color, brightness=1.0, duration=on_s)
        wait(seconds=2 * on_s)
