def c_greet_passerby_no_lights_in_place():
    """When they are near, a happy sound and a body nod, without turning."""
    p = wait_for_person(max_distance=3.0, timeout=10.0)
    if p is None:
        return
    play_sound(sound="happy")
    set_body_pose(pitch=0.3, speed_scale=0.9)
    stand(speed_scale=0.9)
