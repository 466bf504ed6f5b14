def o_look_disappointed_lights_off():
    """Slumps the body low and nose down, with a sad sound, for two seconds, then stands again."""
    set_body_pose(height=-0.15, pitch=0.25, speed_scale=0.3)
    play_sound(sound="sad")
    wait(seconds=2.0)
    stand(speed_scale=0.3)
