def g_disappointed_then_perk_up():
    """Sink and tip the nose down with the sad sound, hold it, then stand up straight again."""
    set_body_pose(height=-0.1, pitch=0.3, speed_scale=0.3)
    play_sound(sound="sad")
    wait(seconds=2.5)
    stand(speed_scale=0.8)
