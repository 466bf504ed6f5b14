def m_proud_head_high_yellow_happy():
    """Standing tall with the nose up, a timed yellow glow, the happy sound once the pose is reached."""
    set_body_pose(height=0.08, pitch=-0.35, speed_scale=0.5)
    set_leds(color="yellow", duration=3.4)
    play_sound(sound="happy")
    wait(seconds=2.8)
    stand(speed_scale=0.5)
    wait(seconds=0.6)
