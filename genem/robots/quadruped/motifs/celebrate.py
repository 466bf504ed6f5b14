def celebrate(color: str = "green", hops: int = 2):
    """Celebrate: joyful happy sound, flashing lights, little hops and a paw wave, to congratulate or for good news.

    color: colour
    hops: 1..5
    """
    set_leds(color=color, pattern="blink", brightness=1.0, duration=1.0 + 0.7 * hops)
    play_sound(sound="happy")
    for i in range(hops):
        set_body_pose(height=0.1, pitch=-0.1, speed_scale=1.0)
        set_body_pose(height=-0.1, speed_scale=1.0)
    stand(speed_scale=0.8)
    wave_front_leg(leg="right", times=1)
