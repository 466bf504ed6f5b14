def b_sneeze_response(pitch: float = 0.2):
    """Face the person once they have stopped, give a concerned little nod and a soft chime."""
    p = wait_for_person(max_distance=1.8, timeout=15.0)
    if p is None:
        return
    wait(seconds=0.8)
    face_person(nearest_person(), speed=0.8)
    set_body_pose(pitch=pitch, roll=0.1, speed_scale=0.5)
    set_body_pose(pitch=0.0, speed_scale=0.5)
    play_sound(sound="chime")
    wait(seconds=1.0)
