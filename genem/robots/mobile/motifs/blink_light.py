def blink_light(color: str = "yellow", times: int = 2, on_s: float = 0.25, off_s: float = 0.25, brightness: float = 1.0):
    """Blink the light: separate quick flashes of a colour, to signal or catch the eye (the robot stays still).

    color: colour
    times: 1..10
    on_s: 0.1..2.0 s
    off_s: 0.1..2.0 s
    brightness: 0.05..1.0
    """
    for i in range(times):
        set_light(color=color, pattern="solid", brightness=brightness, duration=on_s)
        wait(seconds=on_s if i == times - 1 else on_s + off_s)
