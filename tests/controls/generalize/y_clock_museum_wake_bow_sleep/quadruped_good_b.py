def y_clock_museum_wake_bow_sleep():
    """Stands slowly, chimes, makes a deep bow, and lies back down slowly."""
    stand(speed_scale=0.4)
    play_sound(sound="chime")
    set_body_pose(height=-0.05, pitch=0.35, speed_scale=0.5)
    wait(seconds=0.5)
    stand(speed_scale=0.5)
    lie_down(speed_scale=0.4)
    wait(seconds=1.0)
