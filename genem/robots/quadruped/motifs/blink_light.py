def blink_light(color: str = "yellow", times: int = 2, on_s: float = 0.25, off_s: float = 0.25, brightness: float = 1.0):
    """Blink light: flash the body lights a number of times, a quick attention signal.

    color: colour
    times: 1..10
    on_s: 0.1..2.0 s
    off_s: 0.1..2.0 s
    brightness: 0.05..1.0
    """
    for i in range(times):
        set_leds(color=color, brightness=brightness, duration=on_s)
        wait(seconds=on_s if i == times - 1 else on_s + off_s)
