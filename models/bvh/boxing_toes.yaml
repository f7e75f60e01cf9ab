# Maps data:bvh-assimp/Boxing_Toes.bvh (21 joints, ZXY channels, 100 fps, cm) onto
# models/human/gypsy18.yaml. Keys are gypsy18 nodes, values BVH joints (names as in the file).
# BVH joints not listed are dropped: Ab (between Hips and Chest) is composed into chest, so the
# chest's orientation stays exact and only Ab's displacement of the chest is lost; LeftToes and
# RightToes are below the feet, so only the tips of the foot bones ignore their rotation.
description: Boxing_Toes.bvh (assimp test model) onto gypsy18
joints:
  hips: Hips
  chest: Chest
  neck: Neck
  head: Head
  left_collar: LeftCollar
  left_upper_arm: LeftShoulder
  left_forearm: LeftElbow
  left_hand: LeftWrist
  right_collar: RightCollar
  right_upper_arm: RightShoulder
  right_forearm: RightElbow
  right_hand: RightWrist
  left_thigh: LeftHip
  left_shin: LeftKnee
  left_foot: LeftAnkle
  right_thigh: RightHip
  right_shin: RightKnee
  right_foot: RightAnkle
# Where the leaf bones end when the segment lengths come from the BVH (its End Sites).
ends:
  head: Head_end
  left_hand: LeftWrist_end
  right_hand: RightWrist_end
  left_foot: LeftToes_end
  right_foot: RightToes_end
