def shy(seconds: float = 2.0, color: str = "pink"):
    """Shy: bashful or embarrassed, the body lowers and twists away, a soft light glows, then comes back.

    seconds: 0.5..6.0 s
    color: colour
    """
    set_leds(color=color, brightness=0.3, duration=seconds + 1.0)
    set_body_pose(height=-0.08, pitch=0.2, yaw=0.35, speed_scale=0.4)
    wait(seconds=seconds)
    stand(speed_scale=0.4)
