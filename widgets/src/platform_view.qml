// The scene of PlatformView (platform_view.cpp sets the context property `platformScene`, a
// PlatformScene, and drives it):
// no animation, no time-based effect, no temporal antialiasing, so that the same time always
// gives the same picture.
import QtQuick
import QtQuick3D

Item {
    id: root
    readonly property QtObject scene: platformScene

    View3D {
        id: view
        anchors.fill: parent
        camera: camera
        environment: SceneEnvironment {
            backgroundMode: SceneEnvironment.Color
            clearColor: "#e9edf1"
            antialiasingMode: SceneEnvironment.NoAA
            temporalAAEnabled: false
        }

        // A soft key light from above the front left, and a fill from the other side.
        DirectionalLight {
            eulerRotation: Qt.vector3d(-55, -35, 0)
            brightness: 1.0
            ambientColor: Qt.rgba(0.35, 0.35, 0.37, 1)
            castsShadow: true
            shadowMapQuality: Light.ShadowMapQualityHigh
            shadowFactor: 25
        }
        DirectionalLight {
            eulerRotation: Qt.vector3d(-30, 150, 0)
            brightness: 0.35
        }

        // The platform frame (x, y, z up; mm) in Qt Quick 3D's y-up frame: (x, y, z) -> (x, z, -y).
        Node {
            eulerRotation.x: -90

            PerspectiveCamera {
                id: camera
                position: root.scene.cameraPosition
                rotation: root.scene.cameraRotation
                fieldOfView: 35
                // The angle spans the narrower side, so that the platform fits a tall dock as
                // well as a wide one.
                fieldOfViewOrientation: view.width < view.height ? PerspectiveCamera.Horizontal
                                                                 : PerspectiveCamera.Vertical
                clipNear: 10
                clipFar: 200000
            }

            Model {
                source: "#Rectangle"
                position: Qt.vector3d(0, 0, root.scene.floorZ)
                scale: Qt.vector3d(root.scene.floorSize / 100, root.scene.floorSize / 100, 1)
                receivesShadows: true
                materials: DefaultMaterial { diffuseColor: "#d5dade"; specularAmount: 0 }
            }
            Model {
                geometry: root.scene.grid
                position: Qt.vector3d(0, 0, 0.5)
                materials: DefaultMaterial {
                    lighting: DefaultMaterial.NoLighting
                    diffuseColor: "#b7bec5"
                }
            }
            Model {
                geometry: root.scene.basePlate
                castsShadows: false
                receivesShadows: true
                materials: DefaultMaterial { diffuseColor: "#6b7580"; specularAmount: 0 }
            }

            Repeater3D {
                model: 6
                delegate: Node {
                    required property int index
                    readonly property var leg: root.scene.legs[index]
                    Model {
                        source: "#Cylinder"
                        position: leg.position
                        rotation: leg.rotation
                        scale: leg.scale
                        materials: DefaultMaterial { diffuseColor: leg.colour; specularAmount: 0.1 }
                    }
                    Model {
                        source: "#Sphere"
                        position: leg.base
                        scale: root.scene.jointScale
                        materials: DefaultMaterial { diffuseColor: "#4a525a"; specularAmount: 0 }
                    }
                    Model {
                        source: "#Sphere"
                        position: leg.top
                        scale: root.scene.jointScale
                        materials: DefaultMaterial { diffuseColor: "#4a525a"; specularAmount: 0 }
                    }
                }
            }

            // The top plate, the treadmill deck and the scene's platform node ride on the pose.
            Node {
                position: root.scene.topPosition
                rotation: root.scene.topRotation

                Model {
                    geometry: root.scene.topPlate
                    materials: DefaultMaterial { diffuseColor: "#a9b4bf"; specularAmount: 0 }
                }
                Model {
                    source: "#Cube"
                    position: Qt.vector3d(0, 0, root.scene.deckSize.z / 2)
                    scale: root.scene.deckSize.times(0.01)
                    materials: DefaultMaterial { diffuseColor: "#2f3338"; specularAmount: 0 }
                }
                Model {
                    visible: root.scene.hasSceneMesh
                    geometry: root.scene.hasSceneMesh ? root.scene.sceneMesh : null
                    // Mostly see-through, so that a room or a vehicle does not hide the cylinders' colours.
                    materials: DefaultMaterial {
                        vertexColorsEnabled: true
                        diffuseColor: "white"
                        specularAmount: 0
                        opacity: 0.4
                    }
                }
            }
        }
    }
}
